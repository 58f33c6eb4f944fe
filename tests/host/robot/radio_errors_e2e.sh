#!/usr/bin/env bash
# What rd bench and rd flash say, and their exit status, when there is no modem, when a
# tty is there but nothing answers on it, and when the robot restarts in the middle of a
# flash (rd robot with a power cut during the update).
#   radio_errors_e2e.sh RD
set -uo pipefail
rd=$1
work=$(mktemp -d)
pids=()
cleanup() {
    for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
    rm -rf "$work"
}
trap cleanup EXIT
fail() {
    echo "radio_errors_e2e: $*" >&2
    exit 1
}
expect() {  # expect STATUS TEXT -- command...
    local want_status=$1 want=$2
    shift 2
    local out status
    out=$(timeout 60 "$@" 2>&1)
    status=$?
    [[ $status -eq $want_status ]] || fail "$*: exit $status, wanted $want_status: $out"
    [[ $out == *"$want"* ]] || fail "$*: '$out' does not say '$want'"
}
head -c 3000 /dev/urandom >"$work/payload"
"$rd" image pack --board sim --version 1.1.0 "$work/payload" -o "$work/new.rdimg" >/dev/null

# No modem attached.
expect 1 "tty:/dev/rd-no-such-modem: No such file or directory (is the modem plugged in?" \
    "$rd" bench --radio tty:/dev/rd-no-such-modem --robot 3 status
expect 1 "tty:/dev/rd-no-such-modem: No such file or directory" \
    "$rd" flash --radio tty:/dev/rd-no-such-modem --robot 3 "$work/new.rdimg"
expect 1 "usb:ffff:fffe: no such USB device plugged in" "$rd" bench --radio usb:ffff:fffe --robot 3 status

# A tty that exists, with nothing answering on it (a pty nobody serves).
python3 -c "
import os, time
m, s = os.openpty()
print(os.ttyname(s), flush=True)
time.sleep(60)" >"$work/silent" &
pids+=($!)
for _ in $(seq 100); do [[ -s $work/silent ]] && break; sleep 0.05; done
silent=$(head -n1 "$work/silent")
expect 3 "does not answer: no reply to" "$rd" bench --radio "tty:$silent" --robot 3 status
expect 3 "does not answer: no reply to" "$rd" flash --radio "tty:$silent" --robot 3 "$work/new.rdimg"

# The robot restarts in the middle of the flash: the flash starts it over and completes.
timeout 60 "$rd" robot --id 3 --no-flash-file --fault flash-power-cut=6 >"$work/robot" 2>&1 &
pids+=($!)
for _ in $(seq 200); do grep -q '^pty: ' "$work/robot" 2>/dev/null && break; sleep 0.05; done
pty=$(head -n1 "$work/robot")
expect 0 "restarted in the middle of the flash" "$rd" flash --radio "tty:${pty#pty: }" --robot 3 "$work/new.rdimg"
echo "radio_errors_e2e: ok"
