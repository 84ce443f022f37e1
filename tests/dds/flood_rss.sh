#!/bin/bash
# The node's memory under an input flood, over minutes (a benchmark that prints figures,
# not part of `make test`): `rtplan node --sync-wait-ms 200` on loopback, fed RATE ego states
# a second whose stamps no other input carries, for SECONDS; its RSS sampled every 30 s.
# With KIND=objects, as many obstacle lists (kMaxObstacles / 2 each) of other stamps too.
# Usage: flood_rss.sh RTPLAN PROBE SECONDS RATE WORKDIR [objects]
set -euo pipefail
rtplan=$1 probe=$2 secs=$3 rate=$4 work=$5 kind=${6:-}
source "$(dirname "$0")/loopback_env.sh"
pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
"$rtplan" node --sync-wait-ms 200 >"$work/node.log" 2>&1 & node=$!; pids+=($node)
sleep 0.5
"$probe" listen $((secs + 10)) >/dev/null & pids+=($!)
sleep 0.5
"$probe" flood "$secs" "$rate" $kind >"$work/flood.txt" & flood=$!; pids+=($flood)
echo "t_s rss_kb"
samples=()
for ((t = 30; t <= secs; t += 30)); do
  sleep 30
  rss=$(ps -o rss= -p "$node" | tr -d ' ')
  samples+=("$rss")
  echo "$t $rss"
done
wait "$flood"
kill -INT "$node"; wait "$node"
cat "$work/flood.txt"
tail -1 "$work/node.log"
printf '%s\n' "${samples[@]}" | sort -n | awk 'NR == 1 {lo = $1} {hi = $1} END {print "RSS over the run: min " lo " kB, max " hi " kB"}'
