#!/bin/bash
# rtplan node and rtplan sim --dds as two processes on loopback (a domain id per run):
#   equal   the closed loop over DDS reaches the goal and equals the in-process --wire run
#           bit for bit (ego.csv); prints the deviation from the plain in-process run
#   restart the node is killed (SIGKILL) and restarted mid-scenario: the simulation counts
#           missed deadlines and goes on to the goal
#   faults  malformed messages are rejected with a diagnostic (the node lives on), more
#           objects than fit are planned with the nearest and said so, an object of 20
#           predicted paths x 300 poses is planned on (its most confident path); a stale
#           state makes the node publish the braking fallback and say so
#   flood   states without companions at 2,000 a second: the lockstep wait does not starve
#           the output
#   clock   --clock wall: a state stamped long ago is rejected as stale by the node's clock
#   foreign-path  another publisher's ReferencePath (the probe's line) mid-run: the node says
#           its path changed (both ids), and the simulation ends the run with an error that
#           names a path it did not send (before, it drove on into a collision)
#   autoware-path  the route as autoware_planning_msgs/Path (no planner settings: the node
#           finds them with the simulation's ladder): the goal, and the same drive bit for bit
#           as with rtplan_msgs/ReferencePath (the in-process --wire run)
# Usage: node_e2e_test.sh RTPLAN PROBE SCENARIO WORKDIR MODE
set -euo pipefail
rtplan=$1 probe=$2 scenario=$3 work=$4 mode=$5
source "$(dirname "$0")/loopback_env.sh"
node_pid="" probe_pid=""
cleanup() {
  [ -n "$node_pid" ] && kill -9 "$node_pid" 2>/dev/null || true
  [ -n "$probe_pid" ] && kill -9 "$probe_pid" 2>/dev/null || true
}
trap cleanup EXIT
kNoStale=60000  # [ms]: no stale-state brake in a run compared bit for bit
start_node() {
  "$rtplan" node --sync-wait-ms 200 --stale-timeout-ms "${1:-500}" --verbose >>"$work/node.log" 2>&1 &
  node_pid=$!
}
fail() { echo "FAIL: $*"; echo "--- node.log"; tail -20 "$work/node.log" || true; exit 1; }
id=$(basename "$scenario" .xml)

case "$mode" in
equal)
  # Bit for bit needs every plan to answer its state: a stale-state brake (no state for the
  # timeout, wall clock) is what `faults` tests, and a loaded machine (make test -j2) has
  # held a step back 500 ms (CI: ego.csv differed at step 1 after "stale ego state").
  start_node "$kNoStale"
  "$rtplan" sim --dds --out "$work/dds" "$scenario" >"$work/dds.txt" || fail "sim --dds exited $?"
  "$rtplan" sim --wire --out "$work/wire" "$scenario" >/dev/null
  "$rtplan" sim --out "$work/plain" "$scenario" >/dev/null
  grep -q '"outcome": "goal_reached"' "$work/dds/summary.json" || fail "no goal over DDS: $(cat "$work/dds.txt")"
  grep -q '"deadline_misses": 0' "$work/dds/summary.json" || fail "deadline misses in a run without faults"
  cmp "$work/dds/$id/ego.csv" "$work/wire/$id/ego.csv" || fail "DDS run differs from the in-process message run"
  # The bound against the plain in-process run (float32 speeds, quaternions on the wire).
  python3 - "$work/dds/$id/ego.csv" "$work/plain/$id/ego.csv" <<'PY'
import csv, math, sys
a = list(csv.DictReader(open(sys.argv[1]))); b = list(csv.DictReader(open(sys.argv[2])))
assert len(a) == len(b), f"{len(a)} vs {len(b)} steps"
dp = max(math.hypot(float(p['x']) - float(q['x']), float(p['y']) - float(q['y'])) for p, q in zip(a, b))
dv = max(abs(float(p['v']) - float(q['v'])) for p, q in zip(a, b))
print(f"steps {len(a)}: DDS vs plain in-process: max position deviation {dp:.3g} m, max speed deviation {dv:.3g} m/s")
assert dp < 0.01, "more than 1 cm from the in-process run"
PY
  ;;
restart)
  start_node
  "$rtplan" sim --dds --pace-ms 20 --deadline-ms 100 --out "$work/dds" "$scenario" >"$work/dds.txt" &
  sim_pid=$!
  sleep 1.0
  kill -9 "$node_pid"; wait "$node_pid" 2>/dev/null || true
  sleep 0.5
  start_node
  wait "$sim_pid" || fail "sim --dds exited $? after the restart"
  grep -q '"outcome": "goal_reached"' "$work/dds/summary.json" || fail "no goal after the restart: $(cat "$work/dds.txt")"
  misses=$(grep -o '"deadline_misses": [0-9]*' "$work/dds/summary.json" | grep -o '[0-9]*$')
  [ "$misses" -gt 0 ] || fail "the restart caused no missed deadline"
  [ "$(grep -c 'initialised on a new reference path' "$work/node.log")" -ge 2 ] || fail "the restarted node did not get the path"
  echo "restart: goal reached, $misses missed deadlines"
  ;;
foreign-path)
  start_node
  "$rtplan" sim --dds --pace-ms 20 --deadline-ms 100 --out "$work/dds" "$scenario" >"$work/dds.txt" &
  sim_pid=$!
  sleep 1.0
  "$probe" line-path
  status=0
  wait "$sim_pid" || status=$?
  grep -q '"outcome": "error"' "$work/dds/summary.json" || fail "the run did not end in an error: $(cat "$work/dds.txt")"
  grep -q 'the node plans on a reference path this simulation did not send' "$work/dds/summary.json" ||
    fail "the run's message does not name the foreign path: $(grep -o '"message": "[^"]*"' "$work/dds/summary.json")"
  grep -q 'reference path changed ([0-9a-f]\{16\} -> [0-9a-f]\{16\})' "$work/node.log" || fail "the node did not say its path changed"
  echo "foreign-path: the node said its path changed, the run ended: $(grep -o 'the node plans on[^;]*' "$work/dds/summary.json" | head -1) (exit $status)"
  ;;
faults)
  start_node 200
  # Until told to stop (at most 60 s): the simulation in between takes longer on a loaded machine.
  "$probe" listen 60 >"$work/probe.txt" &
  probe_pid=$!
  sleep 0.5
  "$probe" bad-state          # before any path: not initialised
  "$rtplan" sim --dds --out "$work/dds" "$scenario" >/dev/null || fail "sim --dds"
  "$probe" bad-state
  "$probe" too-many-objects
  "$probe" many-paths
  "$probe" empty-path
  sleep 1.0                    # no state since: stale
  kill -TERM "$probe_pid"; wait "$probe_pid"
  kill -INT "$node_pid"; wait "$node_pid" || fail "node exit code $?"; node_pid=""
  grep -q 'message=rejected input: state.pose.pose is not finite' "$work/probe.txt" || fail "NaN state not reported"
  # The same on ROS's /diagnostics (diagnostic_msgs/DiagnosticArray): ERROR for it, OK for plans.
  grep -q 'ros_diagnostics .* level=2 name=rtplan: planner message=rejected input: state.pose.pose is not finite' "$work/probe.txt" ||
    fail "NaN state not on /diagnostics"
  grep -q 'ros_diagnostics .* level=0 name=rtplan: planner' "$work/probe.txt" || fail "no OK cycle on /diagnostics"
  grep -q 'message=.*1 objects beyond kMaxObstacles left out (the farthest)' "$work/probe.txt" || fail "objects beyond capacity not reported"
  grep -q 'message=.*19 less confident predicted paths not used (one per object)' "$work/probe.txt" || fail "an object of 20 paths x 300 poses was not planned on"
  grep -q 'message=rejected input: reference.centre_line needs at least 2 points' "$work/probe.txt" || fail "empty path not reported"
  grep -q 'stale=1 rejected_inputs=[0-9]* message=stale ego state: braking fallback' "$work/probe.txt" || fail "no stale diagnostics"
  grep -q 'stale fallbacks' "$work/node.log" && grep -q '[1-9][0-9]* stale fallbacks' "$work/node.log" || fail "node counted no stale fallback"
  # The stale fallback is a braking trajectory on the wire: its last speed below its first.
  python3 - "$work/probe.txt" <<'PY'
import sys
lines = [l.split() for l in open(sys.argv[1]) if l.startswith("trajectory")]
assert lines, "no trajectory received"
last = lines[-1]  # no state arrived after the simulation: the node's stale fallback
v = [float(last[3 + 7 * i + 4]) for i in range(int(last[2]))]
assert v[-1] < v[0] and all(b <= a + 1e-6 for a, b in zip(v, v[1:])), v
print(f"faults: 2 malformed inputs rejected, objects beyond capacity left out; stale fallback brakes {v[0]:.2f} -> {v[-1]:.2f} m/s")
PY
  ;;
flood)
  # A lockstep node (--sync-wait-ms 200) under a flood of states whose stamps no other
  # input carries: it waited 200 ms for each, 5 plans a second of 2,000 states a second.
  # Now one wait times out and the states after it are planned at once.
  start_node
  "$probe" flood 3 2000 >"$work/flood.txt" || fail "flood"
  rss=$(ps -o rss= -p "$node_pid")
  kill -INT "$node_pid"; wait "$node_pid" || fail "node exit code $?"; node_pid=""
  plans=$(grep -o 'stopped after [0-9]* cycles: [0-9]* plans' "$work/node.log" | grep -o '[0-9]* plans' | grep -o '[0-9]*')
  echo "flood: $(cat "$work/flood.txt"); the node planned $plans of them (RSS $rss kB at the end)"
  [ "$plans" -ge 100 ] || fail "only $plans plans under the flood: the lockstep wait starves the output"
  ;;
clock)
  # --clock wall: the state is judged by the system clock; the probe's state of 1970 is stale.
  "$rtplan" node --clock wall --verbose >>"$work/node.log" 2>&1 &
  node_pid=$!
  "$probe" listen 60 >"$work/probe.txt" &
  probe_pid=$!
  sleep 0.5
  "$probe" line-path
  "$probe" good-state
  sleep 0.3
  kill -TERM "$probe_pid"; wait "$probe_pid"
  kill -INT "$node_pid"; wait "$node_pid" || fail "node exit code $?"; node_pid=""
  grep -q 'message=rejected input: state.header.stamp is stale by the node.s clock' "$work/probe.txt" ||
    fail "a state of 1970 was not rejected as stale by the wall clock"
  echo "clock: a state stamped 42 s after the epoch is stale by the wall clock"
  ;;
autoware-path)
  start_node "$kNoStale"  # compared bit for bit, as in `equal`
  "$rtplan" sim --dds --reference-source autoware-path --out "$work/dds" "$scenario" >"$work/dds.txt" || fail "sim --dds exited $?"
  "$rtplan" sim --wire --out "$work/wire" "$scenario" >/dev/null
  grep -q '"outcome": "goal_reached"' "$work/dds/summary.json" || fail "no goal with the Autoware Path: $(cat "$work/dds.txt")"
  grep -q 'initialised on a new reference path (an Autoware Path)' "$work/node.log" || fail "the node did not take the Path"
  cmp "$work/dds/$id/ego.csv" "$work/wire/$id/ego.csv" || fail "the Path drive differs from the ReferencePath drive"
  echo "autoware-path: goal reached, the drive equals the ReferencePath one"
  ;;
*) echo "unknown mode $mode"; exit 2 ;;
esac
echo "PASS $mode"
