#!/bin/bash
# Fast DDS (an independent implementation, ROS 2's default) receives rtplan's trajectory:
# it subscribes with the ROS 2 type name from fastddsgen -typeros2 and must decode the
# same values that rtplan's own (Cyclone) probe prints for the same samples.
# Usage: fastdds_interop_test.sh RTPLAN PROBE PEER SCENARIO WORKDIR
set -euo pipefail
rtplan=$1 probe=$2 peer=$3 scenario=$4 work=$5
here=$(cd "$(dirname "$0")/../.." && pwd)
export CYCLONEDDS_URI="file://$here/host/dds/cyclonedds_loopback.xml"
export ROS_DOMAIN_ID=$(( ($$ % 200) + 1 ))
rm -rf "$work" && mkdir -p "$work"
pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
"$rtplan" node --sync-wait-ms 200 >"$work/node.log" 2>&1 & pids+=($!)
"$peer" "$ROS_DOMAIN_ID" 8 >"$work/peer.txt" 2>"$work/peer.log" & peer_pid=$!; pids+=($peer_pid)
"$probe" listen 8 >"$work/probe.txt" & probe_pid=$!; pids+=($probe_pid)
sleep 2  # discovery between the two implementations
"$rtplan" sim --dds --pace-ms 10 --out "$work/sim" "$scenario" >/dev/null
wait "$peer_pid" "$probe_pid"
grep '^trajectory' "$work/probe.txt" | sort >"$work/probe.sorted"
grep '^trajectory' "$work/peer.txt" | sort >"$work/peer.sorted" || true
n_peer=$(wc -l <"$work/peer.sorted") n_probe=$(wc -l <"$work/probe.sorted")
cat "$work/peer.log"
[ "$n_peer" -ge 100 ] || { echo "FAIL: Fast DDS received $n_peer trajectories (Cyclone probe: $n_probe)"; exit 1; }
missing=$(comm -23 "$work/peer.sorted" "$work/probe.sorted" | wc -l)
[ "$missing" -eq 0 ] || { echo "FAIL: $missing trajectories decoded differently by Fast DDS"; exit 1; }
echo "PASS: Fast DDS decoded $n_peer trajectories exactly as rtplan's probe ($n_probe)"
