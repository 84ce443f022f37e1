#!/usr/bin/env bash
# rtplan sim --record-every-cycle, then rtplan_replay_host: every cycle of the run is in its
# cycles.bin and replays to the recorded plan; a record cut short is refused (exit 1).
#   tests/embedded/replay_test.sh RTPLAN REPLAY_HOST SCENARIO
set -euo pipefail
rtplan=$1; replay=$2; scenario=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$rtplan" sim --quiet --record-every-cycle --out "$tmp/out" "$scenario" > /dev/null
rec=$(find "$tmp/out" -name cycles.bin)
[ -n "$rec" ] || { echo "FAIL: no cycles.bin"; exit 1; }
steps=$(( $(wc -l < "$(dirname "$rec")/trace.csv") - 1 ))
"$replay" "$rec" > "$tmp/replay.txt"
same=$(grep -c ' recorded same$' "$tmp/replay.txt")
[ "$same" -eq "$steps" ] || { echo "FAIL: $same of $steps cycles replayed to the recorded plan"; exit 1; }
head -c $(( $(stat -c %s "$rec") - 100 )) "$rec" > "$tmp/cut.bin"
if "$replay" "$tmp/cut.bin" > "$tmp/cut.txt"; then echo "FAIL: a record cut short was accepted"; exit 1; fi
grep -q 'error a cycle frame is cut short' "$tmp/cut.txt" || { echo "FAIL: no error for the cut record"; cat "$tmp/cut.txt"; exit 1; }
# The options that plan elsewhere are refused.
if "$rtplan" sim --quiet --record-every-cycle --wire --out "$tmp/w" "$scenario" 2> "$tmp/err.txt"; then echo "FAIL: --wire accepted"; exit 1; fi
grep -q -- '--record-every-cycle records the planner' "$tmp/err.txt" || { echo "FAIL: no message"; cat "$tmp/err.txt"; exit 1; }
echo "ok: $steps cycles recorded and replayed to the recorded plan"
