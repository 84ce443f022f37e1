#!/bin/bash
# rtplan supervisor between a misbehaving stand-in primary and the closed loop, on loopback:
# in every mode the ego stays collision-free and on the road; in `ok` mode it reaches the
# goal with no switch; a fault is detected (the supervisor leaves NORMAL); `alternate`
# (good and bad in turn) switches once and does not flap back.
# With POINTS the stand-in sends that many points per trajectory at varying spacing, as
# Autoware's primaries do (the supervisor resamples them onto its check grid).
# Usage: supervisor_e2e_test.sh RTPLAN SCENARIO WORKDIR MODE [POINTS]
set -euo pipefail
rtplan=$1 scenario=$2 work=$3 mode=$4 points=${5:-0}
source "$(dirname "$0")/loopback_env.sh"
"$rtplan" supervisor --sync-wait-ms 200 --verbose >"$work/supervisor.log" 2>&1 &
sup_pid=$!
trap 'kill -9 $sup_pid 2>/dev/null || true' EXIT
fail() { echo "FAIL: $*"; cat "$work/sim.txt"; tail -20 "$work/supervisor.log"; exit 1; }
# The collide fault bends the plan into the nearest obstacle: at 3 s that is crossing traffic
# beyond the road's edge, so the bent plan leaves the road first (reported as OffRoad); at
# 5 s the nearest obstacle is on the ego's road and the collision check is what must see it.
fault_at=3
[ "$mode" = collide ] && fault_at=5
"$rtplan" sim --dds --primary "$mode" --primary-points "$points" --fault-at $fault_at --out "$work/sim" "$scenario" >"$work/sim.txt" || fail "sim exited $?"
kill -INT $sup_pid; wait $sup_pid || fail "supervisor exit code $?"
outcome=$(grep -o '"outcome": "[a-z_]*"' "$work/sim/summary.json" | cut -d'"' -f4)
summary=$(grep "primary $mode:" "$work/sim.txt" || true)
echo "$mode ($points points): outcome $outcome; $summary"
case "$outcome" in collision|off_road|error) fail "the supervisor let the ego reach '$outcome'" ;; esac
switches=$(grep -o '[0-9]* switches' "$work/supervisor.log" | tail -1 | cut -d' ' -f1)
if [ "$mode" = ok ]; then
  [ "$outcome" = goal_reached ] || fail "ok mode must reach the goal"
  [ "$switches" = 0 ] || fail "ok mode switched $switches times"
else
  echo "$summary" | grep -q "detected at cycle" || fail "the fault was not detected"
  echo "$summary" | grep -q "FALLBACK" || fail "no FALLBACK"
fi
if [ "$mode" = alternate ]; then
  # NORMAL -> FALLBACK once; later only the manoeuvre (after fallback_timeout), never back.
  echo "$summary" | grep -q "NORMAL .*FALLBACK.*NORMAL" && fail "flapping back to NORMAL"
  [ "$switches" -le 2 ] || fail "$switches switches under an alternating primary"
fi
case "$mode" in
  collide) echo "$summary" | grep -q "Collision" || fail "collide not detected as Collision" ;;
  infeasible) echo "$summary" | grep -q "Acceleration" || fail "infeasible not detected as Acceleration" ;;
  garbage) echo "$summary" | grep -qE "NotFinite|Shape" || fail "garbage not detected as NotFinite/Shape" ;;
  stale) echo "$summary" | grep -q "Stale" || fail "stale not detected as Stale" ;;
esac
echo "PASS $mode"
