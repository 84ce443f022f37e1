#!/bin/bash
# Scenario regressions on files of ../shared/scenarios-pool (issue 39: a few per class, their
# outcomes fixed), unpacked from the pool's archive into WORKDIR, driven by `rtplan sim` and,
# where the drive reaches its goal, judged by the independent checker too.
# Usage: pool_regressions.sh RTPLAN POOL_ARCHIVE CHECKER_DIR WORKDIR
set -euo pipefail
rtplan=$1 archive=$2 checker=$3 work=$4
# file | outcome | what its message must say (empty: nothing) | why it is here
cases=(
  # A goal of "this lane at the window's end" (the last two steps): the car passed a queue in
  # the goal lane beside it and found no gap back in time (J_hold, cost.w_goal_hold).
  "DEU_Lohmar-21_1_T-1|goal_reached||goal lane held"
  "CHN_Qingdao-18_2_T-1|goal_reached||goal lane held"
  "USA_Washington-34_15_T-1|goal_reached||goal lane held"
  # The same goal with the lane queued to its end: a lean let the car pass the queue (J_vel
  # outweighs a few decimetres squared); inside the goal now, it stays (J_stay, cost.w_goal_stay).
  "DEU_Flensburg-43_1_T-1|goal_reached||goal lane queued, stayed in"
  "DEU_Flensburg-65_1_T-1|goal_reached||goal lane queued, stayed in"
  # A goal of time only at a roundabout: its 500 m route went round over itself and was
  # refused (PathSelfIntersecting); routed as far as the car gets in its time now.
  "ESP_Toledo-10_1_T-1|goal_reached||time-only route"
  # A goal near the route's end at dt 0.2 s: the route reaches as far beyond it as a
  # candidate gets over the 6 s horizon (it ended 60 m on, and the fast ones were OutsidePath).
  "ZAM_Sandra-4213|goal_reached||route beyond the horizon"
  # Lanelet ids beyond 32 bits (from 3041600000).
  "scenarios_lg_borregas_ave_59|goal_reached||64-bit lanelet ids"
  # A stop goal beside the lane the car swerved from at a crawl: back towards its lateral
  # target over more than the horizon's few metres (a quintic within them turned beyond
  # vehicle.kappa_dot_max, so it held its offset and rolled on past the goal).
  "DEU_Weimar-57_1_T-1|goal_reached||creeping car returns to its lateral target"
  # The route turns round a roundabout into the lane beside the start: no projection tube the
  # car fits held the whole of it (1 m was left, every candidate off the road, an emergency stop
  # hit from behind); a window onto the route moves along it (sim/route_window.hpp).
  "DEU_Aschaffenburg-15_26_T-1|goal_reached||route window round a roundabout"
  # Goals that need a rule broken: the run says which (issue 40 item 6).
  "DEU_Flensburg-38_1_T-1|timeout|the goal needs a rule broken: at the posted limits its area is reached|speed limit"
  # Started above the limit with a faster recorded follower a few metres behind: braking
  # down to the limit was hit from behind; the limit is exceeded only while keeping it meets
  # the follower (rules.exceed_limit_to_avoid_collision, on by default).
  "DEU_Guetersloh-10_4_T-1|goal_reached||limit exceeded ahead of a follower"
  "DEU_Lohmar-41_1_T-1|goal_reached||limit exceeded ahead of a follower"
  # A recorded follower drives on through the red light the car stops for: the line is kept
  # (rules.break_to_avoid_collision is off by default), and the car is hit from behind.
  "BEL_Brussels-82_5_T-1|collision|hit from behind|red light kept"
  # Waiting at a red light whose line lies 8.6 degrees off the path's normal: the car crept
  # onto the line's middle to be there as it opened and its front crossed the line's nearer
  # side a step early, on red-yellow. Held at the nearer end now, and paced to be able to
  # stand; rules.py below must find no violation.
  "DEU_Nuremberg-29_9_T-1|goal_reached||slanted stop line kept"
)
# Runs that the rule checker must find clean.
rules_clean=(DEU_Nuremberg-29_9_T-1)
[ -r "$archive" ] || { echo "SKIP: no pool archive at $archive"; exit 0; }
rm -rf "$work" && mkdir -p "$work/files"
files=()
for c in "${cases[@]}"; do files+=("${c%%|*}.xml"); done
tar -xJf "$archive" -C "$work/files" "${files[@]}"
"$rtplan" sim --jobs 2 --quiet --out "$work/out" "${files[@]/#/$work/files/}" >"$work/sim.txt" || true
fail=0
for c in "${cases[@]}"; do
  IFS='|' read -r stem outcome says why <<<"$c"
  got=$(python3 - "$work/out/summary.json" "$stem" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
runs = d["runs"] if isinstance(d, dict) else d
r = [r for r in runs if r["scenario"] == sys.argv[2]][0]
print(r["outcome"] + "\t" + r.get("message", ""))
PY
)
  if [ "${got%%$'\t'*}" != "$outcome" ]; then echo "FAIL $stem ($why): $got, expected $outcome"; fail=1; continue; fi
  if [ -n "$says" ] && [[ "$got" != *"$says"* ]]; then echo "FAIL $stem ($why): message lacks '$says': $got"; fail=1; continue; fi
  echo "ok   $stem: $outcome ($why)"
done
# The checker agrees with every goal reached but borregas (it takes the ego's own recording,
# from step 0, for an obstacle: see the closing note of issue 39).
/usr/bin/python3 "$checker/score_sim.py" --jobs 2 "$work/out" "${files[@]/#/$work/files/}" >"$work/score.txt" 2>&1 || true
for stem in DEU_Lohmar-21_1_T-1 CHN_Qingdao-18_2_T-1 USA_Washington-34_15_T-1 DEU_Flensburg-43_1_T-1 DEU_Flensburg-65_1_T-1 \
  ESP_Toledo-10_1_T-1 ZAM_Sandra-4213; do
  grep -q "^$stem"$'\t'".*goal_reached"$'\t'"verified=yes" "$work/out/verdicts.txt" || { echo "FAIL $stem: the checker does not verify it"; fail=1; }
done
/usr/bin/python3 "$checker/rules.py" --jobs 2 "$work/out" "${files[@]/#/$work/files/}" >"$work/rules_total.txt" 2>&1 || true
for stem in "${rules_clean[@]}"; do
  grep -q "^$stem"$'\t'".*\"violations\": \[\]" "$work/out/rules.txt" || { echo "FAIL $stem: rules.py finds a violation: $(grep "^$stem" "$work/out/rules.txt" | cut -c1-300)"; fail=1; }
done
exit $fail
