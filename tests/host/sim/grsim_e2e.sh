#!/usr/bin/env bash
# rd playing on another simulator through grSim's protocol, end to end against our own
# (rd sim's grSim port, as rd would play on grSim): `rd sim --opponent external` leaves
# yellow to `rd perceive --soccer --radio grsim:...`, which gets the vision and referee
# over UDP and commands yellow through the grSim port. A grSim replacement puts the ball
# at a yellow robot's front; the robot status grSim-style comes back to rd perceive's
# status port, into its snapshots' telemetry and its recording, and the recording replays
# with the reports in the snapshots (source simulator, the ball sensed).
#   grsim_e2e.sh RD PLAYBOOK_DIR
set -euo pipefail
rd=$1 playbook=$2
work=$(mktemp -d)
sim_pid=
cleanup() {
    [[ -n $sim_pid ]] && kill "$sim_pid" 2>/dev/null || true
    rm -rf "$work"
}
trap cleanup EXIT
fail() {
    echo "grsim_e2e: $*" >&2
    for f in sim.out sim.err perceive.out perceive.err; do
        echo "--- $f:" >&2
        cat "$work/$f" >&2 || true
    done
    exit 1
}
base=$(( 31000 + ($$ % 6000) * 5 ))
grsim_port=$base status_port=$(( base + 1 )) vision_port=$(( base + 2 )) referee_port=$(( base + 3 ))
blue_status_port=$(( base + 4 ))  # ours is not another program: nobody listens
timeout 60 "$rd" sim --headless --quiet --speed 1 --duration 10 --seed 3 --team blue --opponent external \
    --playbook "$playbook" --grsim-port "$grsim_port" --control-port 0 --blue-control-port 0 --yellow-control-port 0 \
    --yellow-status-port "$status_port" --blue-status-port "$blue_status_port" \
    --publish-vision "127.0.0.1:$vision_port" --publish-referee "127.0.0.1:$referee_port" \
    --json "$work/sim.json" >"$work/sim.out" 2>"$work/sim.err" &
sim_pid=$!
cat > "$work/live.toml" <<TOML
[team]
color = "yellow"
[network]
vision_group = ""
vision_port = $vision_port
referee_group = ""
referee_port = $referee_port
TOML
timeout 30 "$rd" perceive --config "$work/live.toml" --soccer --playbook "$playbook" \
    --radio "grsim:127.0.0.1:$grsim_port?team=yellow&status-port=$status_port" \
    --record "$work/recorded.log" --duration 6 >"$work/perceive.out" 2>"$work/perceive.err" &
perceive_pid=$!
sleep 2
# grSim_Packet.replacement: yellow robot 1 at (1, 1) facing +x, the ball at its front.
python3 - "$grsim_port" <<'PY'
import socket, struct, sys, time
def key(field, wire): return bytes([field << 3 | wire])
def f64(field, v): return key(field, 1) + struct.pack("<d", v)
def var(field, v): return key(field, 0) + bytes([v])
def msg(field, body): return key(field, 2) + bytes([len(body)]) + body
robot = f64(1, 1.0) + f64(2, 1.0) + f64(3, 0.0) + var(4, 1) + var(5, 1) + var(6, 1)
ball = f64(1, 1.0 + 0.0633 + 0.0215 + 0.002) + f64(2, 1.0) + f64(3, 0.0) + f64(4, 0.0)  # at the flat front
packet = msg(2, msg(1, ball) + msg(2, robot))
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
for _ in range(3):  # again a moment later: the robot, commanded away, may have left the ball
    s.sendto(packet, ("127.0.0.1", int(sys.argv[1])))
    time.sleep(0.3)
PY
wait "$perceive_pid" || fail "rd perceive failed"
wait "$sim_pid" || fail "rd sim failed"
sim_pid=
radio_line=$(grep '^radio ' "$work/perceive.out" | tail -n1)
echo "$radio_line"
[[ $radio_line =~ batches\ sent\ ([0-9]+)\ refused\ 0.*simulator\ reports\ ([0-9]+),\ damaged\ 0 ]] ||
    fail "radio line: '$radio_line'"
sent=${BASH_REMATCH[1]} reports=${BASH_REMATCH[2]}
(( sent >= 100 )) || fail "only $sent batches sent"
(( reports >= 1 )) || fail "no robot status came back"
grep -q "control ports: [1-9][0-9]* grSim packets" "$work/sim.out" || fail "rd sim got no grSim packets"
timeout 60 "$rd" replay "$work/recorded.log" --json >"$work/replay.jsonl" 2>"$work/replay.err" ||
    fail "rd replay failed: $(cat "$work/replay.err")"
timeout 60 "$rd" replay "$work/recorded.log" >"$work/replay.out" 2>&1 || fail "rd replay failed"
grep -q "^ours: simulator reports [1-9][0-9]* (refused 0)" "$work/replay.out" ||
    fail "no simulator reports in the recording: $(cat "$work/replay.out")"
grep -q '"id":1,"source":"simulator","sequence":null,"battery_V":null,"capacitor_V":null,"ir_pairs_blocked":null,"ball_sensed":true' \
    "$work/replay.jsonl" || fail "no snapshot with yellow robot 1's ball contact from the simulator"
grep '^ours: ' "$work/replay.out"
echo "grsim_e2e: ok"
