#!/usr/bin/env bash
# Every rd bench command against rd robot over its pseudo-terminal, each checked against
# what rd robot saw (kicks, parameters stored) and what the robot reported. In real time:
# the bench's own timing is in wall seconds.
#   bench_e2e.sh RD
set -euo pipefail
rd=$1
work=$(mktemp -d)
pid=
cleanup() {
    [[ -n $pid ]] && kill "$pid" 2>/dev/null || true
    rm -rf "$work"
}
trap cleanup EXIT
fail() {
    echo "bench_e2e: $*" >&2
    echo "--- rd robot said:" >&2
    cat "$work/out" >&2 || true
    exit 1
}
timeout 120 "$rd" robot --id 3 --flash-dir "$work/flash" >"$work/out" 2>&1 &
pid=$!
for _ in $(seq 200); do
    [[ -s $work/out ]] && break
    sleep 0.05
done
pty=$(head -n1 "$work/out")
[[ $pty =~ ^pty:\ /dev/pts/[0-9]+$ ]] || fail "no pty line"
bench() { timeout 60 "$rd" bench --radio "tty:${pty#pty: }" --robot 3 "$@"; }
expect() {  # expect WHAT -- bench arguments...
    local want=$1
    shift
    local out
    out=$(bench "$@" 2>&1) || fail "rd bench $* failed: $out"
    [[ $out == *"$want"* ]] || fail "rd bench $*: '$out' does not say '$want'"
    echo "$out"
}
expect "robot 3 (modem 004): battery" status --for 1
expect "IR pair 0 clear, pair 1 clear, pair 2 clear; ball not seen" ir --for 0.5
expect "robot 3: fired: capacitor" kick 3 --yes
expect "robot 3: recharged to" chip 2 --yes
expect "robot 3: discharged from" discharge --yes
expect "after" charge 170
expect "roller at 90% after" dribble 400 --for 2
expect "wheel 3: asked +20.0 rad/s" wheels --for 1.2
expect "kicker.target = 200 V" param get kicker.target
expect "kick.straight.c1 = 0.4 ms/(m/s) (was 0.35 ms/(m/s)), stored" param set kick.straight.c1 0.4
expect "0x0211 kick.straight.c1" param list
# Refusals, each with its reason and exit status.
out=$(bench kick 3 2>&1) && fail "a kick without --yes went through"
[[ $out == *"add --yes"* ]] || fail "kick without --yes: '$out'"
out=$(bench param set kicker.target 900 2>&1) && fail "an out-of-range value went through"
[[ $out == *"takes 150..200 V"* ]] || fail "param set out of range: '$out'"
kill -INT "$pid"
wait "$pid" || true
pid=
grep -q "robot 3: straight kick without a ball" "$work/out" || fail "rd robot saw no straight kick"
grep -q "robot 3: chip kick without a ball" "$work/out" || fail "rd robot saw no chip"
echo "bench_e2e: ok"
