#!/usr/bin/env bash
# The live host loop over the radio, end to end: `rd perceive --soccer --radio tty:PTY`
# receives a match over UDP and sends its command batches through the Futaba modem
# protocol to six robots of `rd robot` on its pseudo-terminal; the robots act on them,
# their telemetry comes back into the loop (recorded in the SSL log with the batches),
# and the recording replays with every batch matched byte for byte.
#   perceive_radio_e2e.sh RD MAKE_MATCH_LOG PLAY_LOG_UDP PLAYBOOK_DIR
set -euo pipefail
rd=$1 make_log=$2 play=$3 playbook=$4
work=$(mktemp -d)
pid=
cleanup() {
    [[ -n $pid ]] && kill "$pid" 2>/dev/null || true
    rm -rf "$work"
}
trap cleanup EXIT
fail() {
    echo "perceive_radio_e2e: $*" >&2
    echo "--- rd perceive said:" >&2
    cat "$work/perceive.out" "$work/perceive.err" >&2 || true
    echo "--- rd robot said:" >&2
    cat "$work/robot.out" >&2 || true
    exit 1
}
"$make_log" "$work/input.log.gz" 3
timeout 60 "$rd" robot --id 0 --id 1 --id 2 --id 3 --id 4 --id 5 --flash-dir "$work/flash" >"$work/robot.out" 2>&1 &
pid=$!
for _ in $(seq 200); do
    [[ -s $work/robot.out ]] && break
    sleep 0.05
done
pty=$(head -n1 "$work/robot.out")
[[ $pty =~ ^pty:\ /dev/pts/[0-9]+$ ]] || fail "no pty line"
vision_port=$(( 30000 + ($$ % 15000) * 2 ))
referee_port=$(( vision_port + 1 ))
cat > "$work/live.toml" <<TOML
[network]
vision_group = ""
vision_port = $vision_port
referee_group = ""
referee_port = $referee_port
TOML
timeout 30 "$rd" perceive --config "$work/live.toml" --soccer --playbook "$playbook" --radio "tty:${pty#pty: }" \
    --record "$work/recorded.log" --duration 5 >"$work/perceive.out" 2>"$work/perceive.err" &
perceive_pid=$!
sleep 0.5
timeout 20 "$play" "$work/input.log.gz" "$vision_port" "$referee_port"
wait "$perceive_pid" || fail "rd perceive failed"
kill -INT "$pid"
wait "$pid" || true
pid=
radio_line=$(grep '^radio ' "$work/perceive.out" | tail -n1)
echo "$radio_line"
[[ $radio_line =~ batches\ sent\ ([0-9]+)\ refused\ 0\;\ modem\ delivered\ ([0-9]+),.*telemetry\ ([0-9]+)\ \(dropped\ 0\) ]] ||
    fail "radio line: '$radio_line'"
sent=${BASH_REMATCH[1]} delivered=${BASH_REMATCH[2]} telemetry=${BASH_REMATCH[3]}
# 60 Hz for 3 s; on a quiet machine every one is delivered. The thresholds leave room for
# a loaded one, where the simulated modems fall behind real time and the newest batch
# replaces those still waiting, as on the air.
(( sent >= 100 )) || fail "only $sent batches sent"
(( delivered >= 30 )) || fail "only $delivered sends delivered (P1 then P0)"
(( telemetry >= 30 )) || fail "only $telemetry telemetry frames back (6 robots at 10 Hz for 3 s)"
# Every robot acted on the batches (the modem's broadcast, the robots' own decode).
for id in 0 1 2 3 4 5; do
    accepted=$(sed -n "s/^  robot $id: \([0-9]*\) commands accepted.*/\1/p" "$work/robot.out")
    [[ -n $accepted ]] && (( accepted >= 10 )) || fail "robot $id accepted '${accepted}' commands"
done
timeout 60 "$rd" replay "$work/recorded.log" --soccer --playbook "$playbook" >"$work/replay.out" ||
    fail "rd replay --soccer of the recording failed: $(cat "$work/replay.out")"
grep -q "^ours: telemetry [1-9][0-9]* (refused 0)" "$work/replay.out" || fail "no telemetry in the recording"
grep -q "^recorded batches: [1-9][0-9]* matched, 0 differed, 0 unrecorded, 0 recorded only$" "$work/replay.out" ||
    fail "the recording does not replay: $(cat "$work/replay.out")"
grep '^ours: \|^recorded batches' "$work/replay.out"
echo "perceive_radio_e2e: ok"
