#!/usr/bin/env bash
# A live run recorded and replayed, end to end through `rd`: `rd perceive --soccer
# --record` receives a match over UDP on the wall clock (commands leave whenever the host
# got round to them), then `rd replay --soccer` of that recording must make every batch
# again, byte for byte.
# The controller is the soccer engine on the shipped play book.
#   live_record_replay.sh RD MAKE_MATCH_LOG PLAY_LOG_UDP WORK_DIR PLAYBOOK_DIR
set -euo pipefail
rd=$1 make_log=$2 play=$3 work=$4 playbook=$5
input="$work/live-input.log.gz"
recorded="$work/live-recorded.log"
rm -f "$recorded"
"$make_log" "$input" 3
# Unicast on loopback; ports from the process id, so parallel runs do not share them.
vision_port=$(( 30000 + ($$ % 15000) * 2 ))
referee_port=$(( vision_port + 1 ))
cat > "$work/live.toml" <<TOML
[network]
vision_group = ""
vision_port = $vision_port
referee_group = ""
referee_port = $referee_port
TOML
timeout 30 "$rd" perceive --config "$work/live.toml" --soccer --playbook "$playbook" --record "$recorded" \
    --duration 5 > "$work/perceive.out" &
rd_pid=$!
sleep 0.5
timeout 20 "$play" "$input" "$vision_port" "$referee_port"
wait "$rd_pid"
tail -n 3 "$work/perceive.out"
replay_rc=0
timeout 60 "$rd" replay "$recorded" --soccer --playbook "$playbook" > "$work/replay.out" || replay_rc=$?
cat "$work/replay.out"
if [[ $replay_rc -ne 0 ]]; then
    echo "FAIL: rd replay --soccer exit $replay_rc" >&2
    exit 1
fi
matched=$(sed -n 's/^recorded batches: \([0-9]*\) matched, 0 differed, 0 unrecorded, 0 recorded only$/\1/p' \
    "$work/replay.out")
if [[ -z "$matched" || "$matched" -lt 100 ]]; then
    echo "FAIL: expected at least 100 recorded batches, all matched" >&2
    exit 1
fi
live_digest=$(sed -n 's/^snapshots [0-9]*, digest \([0-9a-f]*\)$/\1/p' "$work/perceive.out")
replay_digest=$(sed -n 's/^records .*, snapshots [0-9]*, digest \([0-9a-f]*\)$/\1/p' "$work/replay.out")
if [[ -z "$live_digest" || "$live_digest" != "$replay_digest" ]]; then
    echo "FAIL: live snapshots digest '$live_digest', replayed '$replay_digest'" >&2
    exit 1
fi
echo "live run replayed: $matched batches matched byte for byte, snapshots digest $live_digest"
