#!/usr/bin/env bash
# rd robot end to end: it prints its port on the first line, a host tool (rd bench) talks
# to the robot through it (telemetry back, a kick fired and seen by both ends), and
# SIGINT (Ctrl-C) stops it cleanly with its summary. On a pty: bytes that came while no
# host had it open are not waiting for the next one.
#   robot_port_e2e.sh RD pty|udp
set -euo pipefail
rd=$1
mode=$2
work=$(mktemp -d)
pid=
cleanup() {
    [[ -n $pid ]] && kill "$pid" 2>/dev/null || true
    rm -rf "$work"
}
trap cleanup EXIT
fail() {
    echo "robot_port_e2e ($mode): $*" >&2
    echo "--- rd robot said:" >&2
    cat "$work/out" >&2 || true
    exit 1
}

port_option=()
[[ $mode == udp ]] && port_option=(--udp 0)
timeout 90 "$rd" robot --id 3 --flash-dir "$work/flash" "${port_option[@]}" >"$work/out" 2>&1 &
pid=$!
for _ in $(seq 200); do
    [[ -s $work/out ]] && break
    sleep 0.05
done
first=$(head -n1 "$work/out")
case $mode in
    pty) [[ $first =~ ^pty:\ /dev/pts/[0-9]+$ ]] || fail "first line is not 'pty: /dev/pts/N': '$first'"
         radio="tty:${first#pty: }" ;;
    udp) [[ $first =~ ^udp:\ 127\.0\.0\.1:[0-9]+$ ]] || fail "first line is not 'udp: 127.0.0.1:PORT': '$first'"
         radio="udp:${first#udp: }" ;;
esac

if [[ $mode == pty ]]; then
    # Two seconds of telemetry (20 packets) went out while nobody had the pty open: none
    # of it may be waiting. Opened raw and read for 150 ms without a flush of our own.
    sleep 2
    python3 - "${first#pty: }" <<'PY' || fail "old bytes waited in the pty"
import os, sys, termios, time, tty
fd = os.open(sys.argv[1], os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
tty.setraw(fd)
got = b""
end = time.time() + 0.15
while time.time() < end:
    try:
        got += os.read(fd, 4096)
    except BlockingIOError:
        time.sleep(0.005)
packets = got.count(b"RBN")
print(f"after opening: {len(got)} bytes, {packets} packets")
sys.exit(0 if packets <= 2 else 1)
PY
fi

timeout 30 "$rd" bench --radio "$radio" --robot 3 status --for 1 >"$work/status" || fail "bench status failed: $(cat "$work/status")"
grep -q "robot 3 (modem 004): battery 15" "$work/status" || fail "no telemetry in: $(cat "$work/status")"
timeout 30 "$rd" bench --radio "$radio" --robot 3 kick 3 --yes >"$work/kick" || fail "bench kick failed: $(cat "$work/kick")"
grep -q "robot 3: fired: capacitor" "$work/kick" || fail "no kick in: $(cat "$work/kick")"

kill -INT "$pid"
status=0
wait "$pid" || status=$?
pid=
[[ $status -eq 0 ]] || fail "exit status $status after SIGINT"
grep -q "^rd robot: stopped after" "$work/out" || fail "no summary after SIGINT"
grep -q "robot 3: straight kick without a ball" "$work/out" || fail "rd robot did not see the kick"
grep -Eq "robot 3: [0-9]+ commands accepted, 0 bad CRC" "$work/out" || fail "damaged frames were counted"
echo "robot_port_e2e ($mode): ok"
