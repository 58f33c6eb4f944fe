#!/usr/bin/env bash
# rd flash against rd robot over its pseudo-terminal, the power cut at many points of the
# update: the flash begin's erase, the unit holding the image header, every other unit
# (every 1/51 of the image), the commit mark, and points of the install at the restart.
# The first rd flash gives up when the robot restarts under it (--restarts 0); the robot
# must come back bootable, and a second rd flash must complete. Then: images refused
# before anything is erased (another board, truncated, corrupted), and --all on 6 robots.
# rd robot runs at 8x real time to keep this short.
#   flash_e2e.sh RD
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
    echo "flash_e2e: $*" >&2
    echo "--- rd robot said:" >&2
    cat "$work/out" >&2 || true
    exit 1
}
start_robot() {  # start_robot DIR rd-robot-options...
    local dir=$1
    shift
    rm -f "$work/out"  # not the last robot's: the new one's redirection may come after our first look
    timeout 120 "$rd" robot --speed 8 --flash-dir "$dir" "$@" >"$work/out" 2>&1 &
    pid=$!
    for _ in $(seq 500); do
        grep -q '^pty: ' "$work/out" 2>/dev/null && break
        sleep 0.02
    done
    local first
    first=$(head -n1 "$work/out")
    [[ $first =~ ^pty:\ /dev/pts/[0-9]+$ ]] || fail "no pty line: '$first' (starting rd robot $*)"
    radio="tty:${first#pty: }"
}
stop_robot() {
    kill -INT "$pid"
    wait "$pid" || true
    pid=
}

# 12800 bytes of payload: with the 32-byte header, 51 program units of 256 bytes.
head -c 12800 /dev/urandom >"$work/payload"
"$rd" image pack --board sim --version 1.1.0 "$work/payload" -o "$work/new.rdimg" >/dev/null
# Operations of one update: the erase (1), the units (2..52; the header is in unit 2), the
# commit mark (53); of its install: 2 erases (54, 55), 51 units (56..106), the installed mark (107).
points=($(seq 1 53) 54 56 70 90 106 107)
for cut in "${points[@]}"; do
    start_robot "$work/cut$cut" --id 3 --fault "flash-power-cut=$cut"
    first_status=0
    timeout 60 "$rd" flash --radio "$radio" --robot 3 "$work/new.rdimg" --restarts 0 >"$work/first" 2>&1 ||
        first_status=$?
    [[ $first_status -eq 0 || $first_status -eq 5 ]] || fail "cut $cut: first flash exit $first_status: $(cat "$work/first")"
    timeout 60 "$rd" flash --radio "$radio" --robot 3 "$work/new.rdimg" >"$work/second" 2>&1 ||
        fail "cut $cut: the second flash failed: $(cat "$work/first") $(cat "$work/second")"
    grep -q "robot 3: 1\.[01]\.0 -> 1\.1\.0" "$work/second" || fail "cut $cut: not running 1.1.0: $(cat "$work/second")"
    stop_robot
    grep -q "robot 3: off (power cut)" "$work/out" || fail "cut $cut: the power was never cut"
    grep -q "robot 3: on, running 1\.[01]\.0" "$work/out" || fail "cut $cut: the robot did not come back"
done
echo "flash_e2e: ${#points[@]} interruption points, a bootable robot and a completed second flash after each"

# Refused before anything is erased: the robot's update area file must stay blank.
start_robot "$work/refuse" --id 3
"$rd" image pack --board gen5 --version 2.0.0 "$work/payload" -o "$work/gen5.rdimg" >/dev/null
out=$(timeout 60 "$rd" flash --radio "$radio" --robot 3 "$work/gen5.rdimg" 2>&1) && fail "a gen5 image was flashed"
[[ $out == *"refused: the image is for board gen5, this robot is board sim (nothing was erased)"* ]] || fail "gen5: $out"
head -c 5000 "$work/new.rdimg" >"$work/truncated.rdimg"
out=$(timeout 60 "$rd" flash --radio "$radio" --robot 3 "$work/truncated.rdimg" 2>&1) && fail "a truncated image went"
[[ $out == *"refused before anything was sent"*"truncated"* ]] || fail "truncated: $out"
cp "$work/new.rdimg" "$work/corrupted.rdimg"
printf '\x5a' | dd of="$work/corrupted.rdimg" bs=1 seek=4000 conv=notrunc status=none
out=$(timeout 60 "$rd" flash --radio "$radio" --robot 3 "$work/corrupted.rdimg" 2>&1) && fail "a corrupted image went"
[[ $out == *"corrupted: the payload's CRC-32"* ]] || fail "corrupted: $out"
stop_robot
python3 - "$work/refuse/team1-robot3.image.update" <<'PY' || fail "the update area was written"
import sys
data = open(sys.argv[1], "rb").read()
units = int.from_bytes(data[8:12], "little") // 256
sys.exit(1 if any(data[16:16 + units]) else 0)
PY

# All six at once.
start_robot "$work/all" --id 0 --id 1 --id 2 --id 3 --id 4 --id 5
timeout 120 "$rd" flash --radio "$radio" --all "$work/new.rdimg" >"$work/all.txt" 2>&1 || fail "--all: $(cat "$work/all.txt")"
for id in 0 1 2 3 4 5; do
    grep -q "robot $id: 1.0.0 -> 1.1.0" "$work/all.txt" || fail "--all: robot $id: $(cat "$work/all.txt")"
done
grep -q "rd flash: 6 of 6 robots flashed" "$work/all.txt" || fail "--all summary: $(cat "$work/all.txt")"
stop_robot
# Over a cable to one robot: rd robot wires the robot's UART to its pty, rd plays the modem.
start_robot "$work/cable" --id 3 --cable
timeout 60 "$rd" flash --radio "$radio?cable=1" --robot 3 "$work/new.rdimg" >"$work/cable.txt" 2>&1 ||
    fail "over a cable: $(cat "$work/cable.txt")"
grep -q "robot 3: 1.0.0 -> 1.1.0" "$work/cable.txt" || fail "over a cable: $(cat "$work/cable.txt")"
stop_robot
echo "flash_e2e: ok"
