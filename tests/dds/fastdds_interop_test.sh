#!/bin/bash
# Fast DDS (an independent implementation, ROS 2's default) receives rtplan's trajectory:
# it subscribes with the ROS 2 type name from fastddsgen -typeros2 and must decode the
# same values that rtplan's own (Cyclone) probe prints for the same samples.
# Usage: fastdds_interop_test.sh RTPLAN PROBE PEER SCENARIO WORKDIR
set -euo pipefail
rtplan=$1 probe=$2 peer=$3 scenario=$4 work=$5
source "$(dirname "$0")/loopback_env.sh"
pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
"$rtplan" node --sync-wait-ms 200 >"$work/node.log" 2>&1 & pids+=($!)
# In the sanitizer build, ASan reports a new-delete-type-mismatch inside Debian's
# libfastrtps 2.9 at shutdown (StatisticsReaderImpl freed as an RTPSReader, all in the
# library's frames): not rtplan's code, so that one check is off for the peer alone.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}new_delete_type_mismatch=0" \
  "$peer" "$ROS_DOMAIN_ID" 8 >"$work/peer.txt" 2>"$work/peer.log" & peer_pid=$!; pids+=($peer_pid)
"$probe" listen 8 >"$work/probe.txt" & probe_pid=$!; pids+=($probe_pid)
sleep 2  # discovery between the two implementations
"$rtplan" sim --dds --pace-ms 10 --out "$work/sim" "$scenario" >/dev/null
peer_rc=0; wait "$peer_pid" || peer_rc=$?
wait "$probe_pid"
cat "$work/peer.log"
if (( peer_rc != 0 )); then echo "FAIL: the Fast DDS peer exited with $peer_rc" >&2; exit 1; fi
# Compare the samples both received (by stamp): each must be decoded to the same values.
python3 - "$work/peer.txt" "$work/probe.txt" <<'PY'
import sys
def load(path):
    return {l.split()[1]: l.strip() for l in open(path) if l.startswith("trajectory")}
peer, probe = load(sys.argv[1]), load(sys.argv[2])
common = sorted(set(peer) & set(probe))
differ = [s for s in common if peer[s] != probe[s]]
print(f"Fast DDS received {len(peer)} trajectories, rtplan's probe {len(probe)}, both {len(common)}")
assert len(common) >= 100, "too few trajectories reached both subscribers"
assert not differ, f"{len(differ)} decoded differently, first at stamp {differ[0]}"
print(f"PASS: Fast DDS decoded all {len(common)} common trajectories exactly as rtplan's probe")
PY
