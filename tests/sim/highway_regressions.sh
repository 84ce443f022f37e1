#!/bin/bash
# Highway recordings as CommonRoad's highD files are (tests/sim/synthetic_highway.py: a
# 0.04 s step, a recorded car replaced by the ego, its follower driving on as recorded) in
# dense traffic: every run reaches its goal, and the independent checker verifies it.
# Planned at the scenario's 0.04 s step, 30 steps saw 1.2 s ahead and 2 of these 12 ended
# beside their goal (sim/plan_sample.hpp: the planner keeps its own 0.1 s step).
# Usage: highway_regressions.sh RTPLAN CHECKER_DIR WORKDIR
set -euo pipefail
rtplan=$1 checker=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
[ -r "$checker/score_sim.py" ] || { echo "SKIP: no checker at $checker"; exit 0; }
rm -rf "$work" && mkdir -p "$work"
/usr/bin/python3 "$here/synthetic_highway.py" --files 4 --seed 2 --traffic dense "$work/files" >/dev/null
"$rtplan" sim --jobs 2 --quiet --no-plots --out "$work/out" "$work"/files/*.xml >"$work/sim.txt" || true
/usr/bin/python3 "$checker/score_sim.py" --jobs 2 "$work/out" "$work"/files/*.xml >"$work/score.txt" 2>&1 || true
fail=0
for f in "$work"/files/*.xml; do
  stem=$(basename "$f" .xml)
  if grep -q "^$stem"$'\t'".*goal_reached"$'\t'"verified=yes" "$work/out/verdicts.txt"; then
    echo "ok   $stem"
  else
    echo "FAIL $stem: $(grep "^$stem " "$work/sim.txt" || echo 'no row')"
    fail=1
  fi
done
[ "$(ls "$work"/files/*.xml | wc -l)" -eq 12 ] || { echo "FAIL: the generator made $(ls "$work"/files/*.xml | wc -l) files, not 12"; fail=1; }
exit $fail
