#!/usr/bin/env bash
# The main job, one after the other:
#   0. a match: rd sim, our play book against the scripted opponent, 120 simulated
#      seconds in real time, watched in the browser at the URL it prints (the web view at
#      ${RD_VIEW_ADDRESS:-127.0.0.1:8080}; RD_HEADLESS=1: headless, as fast as it goes);
#   1. the robots on the desk and the radio to them: six simulated robots (the real
#      firmware on a physical model, behind simulated Futaba modems) on a pseudo-terminal
#      (`rd robot`), one of them on the bench (`rd bench`: status, a kick), and a new
#      firmware image put on all six (`rd flash --all`), then the host loop live over the
#      radio (`rd perceive --soccer --radio`: a match over UDP, the engine's commands to
#      the six robots, their telemetry back);
#   2. perception: a 10-second synthetic match (4 cameras, 2 x 11 robots, ball, referee)
#      written as an SSL log file and replayed through SSL-Vision decode, the Kalman
#      tracker, the referee state and the world snapshots (`rd replay`).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./toolchain/install-deps.sh native
cmake --preset native >/dev/null
cmake --build --preset native -j "${RD_JOBS:-2}" --target rd make_match_log play_log_udp
rd=./build/native/host/rd
if [[ -n ${RD_HEADLESS:-} ]]; then
    timeout 900 "$rd" sim --headless --duration 120 --seed 1 --opponent scripted
else
    timeout 900 "$rd" sim --duration 120 --seed 1 --opponent scripted --view-address "${RD_VIEW_ADDRESS:-127.0.0.1:8080}"
fi
work=$(mktemp -d)
robot_pid=
cleanup() {
    [[ -n $robot_pid ]] && kill -INT "$robot_pid" 2>/dev/null && wait "$robot_pid" || true
    rm -rf "$work"
}
trap cleanup EXIT

timeout 300 "$rd" robot --id 0 --id 1 --id 2 --id 3 --id 4 --id 5 --no-flash-file >"$work/robot" 2>&1 &
robot_pid=$!
for _ in $(seq 200); do grep -q '^pty: ' "$work/robot" 2>/dev/null && break; sleep 0.05; done
radio="tty:$(head -n1 "$work/robot" | sed 's/^pty: //')"
echo "robots on the desk: $(head -n1 "$work/robot")"
"$rd" bench --radio "$radio" --robot 0 status --for 1
"$rd" bench --radio "$radio" --robot 0 kick 3 --yes
head -c 20000 /dev/urandom >"$work/payload"
"$rd" image pack --board sim --version 1.1.0 "$work/payload" -o "$work/new.rdimg"
"$rd" flash --radio "$radio" --all "$work/new.rdimg"
# The live host loop over the radio: the first 3 s of a match over UDP into rd perceive,
# the soccer engine's batches to the six robots, their telemetry back.
./build/native/tests/host/support/make_match_log "$work/live.log.gz" 3 >/dev/null
vision_port=$(( 30000 + ($$ % 15000) * 2 ))
printf '[network]\nvision_group = ""\nvision_port = %d\nreferee_group = ""\nreferee_port = %d\n' \
    "$vision_port" $(( vision_port + 1 )) >"$work/live.toml"
echo "the host loop over the radio: rd perceive --soccer --radio $radio"
timeout 30 "$rd" perceive --config "$work/live.toml" --soccer --radio "$radio" --duration 4 >"$work/perceive" &
perceive_pid=$!
sleep 0.5
./build/native/tests/host/support/play_log_udp "$work/live.log.gz" "$vision_port" $(( vision_port + 1 )) >/dev/null
wait "$perceive_pid"
tail -n 4 "$work/perceive"
kill -INT "$robot_pid"
wait "$robot_pid" || true
robot_pid=
cat "$work/robot"
echo
log="build/native/synthetic-match.log.gz"
./build/native/tests/host/support/make_match_log "$log" 10
echo "perception: replaying $log"
"$rd" replay "$log"
