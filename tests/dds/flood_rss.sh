#!/bin/bash
# Memory of `rtplan node` or `rtplan supervisor` under an input flood, over minutes (a
# benchmark that prints figures, not part of `make test`): the process on loopback with
# --sync-wait-ms 200, fed RATE ego states a second whose stamps no other input carries, for
# SECONDS; its RSS sampled 5 s after the start and then every 30 s.
# KIND=objects: as many obstacle lists (kMaxObstacles / 2 each) of other stamps too.
# KIND=mixed: valid and malformed inputs in turn (NaN, zero and out-of-range stamps, NaN
# obstacle poses) and 200-point primary trajectories (every other one with a NaN).
# Usage: flood_rss.sh RTPLAN PROBE SECONDS RATE WORKDIR [KIND [node|supervisor]]
set -euo pipefail
rtplan=$1 probe=$2 secs=$3 rate=$4 work=$5 kind=${6:-} process=${7:-node}
source "$(dirname "$0")/loopback_env.sh"
pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
"$rtplan" "$process" --sync-wait-ms 200 >"$work/$process.log" 2>&1 & target=$!; pids+=($target)
sleep 0.5
"$probe" listen $((secs + 10)) >/dev/null & pids+=($!)
sleep 0.5
"$probe" flood "$secs" "$rate" $kind >"$work/flood.txt" & flood=$!; pids+=($flood)
echo "rtplan $process, ${kind:-states} flood at $rate/s for $secs s"
echo "t_s rss_kb"
samples=()
sample() {
  local rss
  rss=$(ps -o rss= -p "$target" | tr -d ' ')
  samples+=("$rss")
  echo "$1 $rss"
}
sleep 5
sample 5
for ((t = 30; t <= secs; t += 30)); do
  sleep $((t == 30 ? 25 : 30))
  sample "$t"
done
wait "$flood"
kill -INT "$target"; wait "$target"
cat "$work/flood.txt"
tail -1 "$work/$process.log"
printf '%s\n' "${samples[@]}" | awk 'NR == 1 {start = $1; lo = $1; hi = $1} {end = $1; if ($1 < lo) lo = $1; if ($1 > hi) hi = $1}
  END {print "RSS over the run: start " start " kB, end " end " kB, min " lo " kB, max " hi " kB"}'
