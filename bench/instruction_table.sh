#!/usr/bin/env bash
# Issue 20's table: executed instructions per trajectory (callgrind, the difference of two
# runs with different --cycles; bench/instructions.sh) for each case, beside its target.
#   bench/instruction_table.sh   (RTPLAN_BIN: the rtplan binary, default build/bin/rtplan)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
row() {  # label, target, then instructions.sh's arguments
  local label=$1 target=$2; shift 2
  local out
  out=$(bash "$here/instructions.sh" "$@")
  printf '| %s | %s | %s |\n' "$label" "$(echo "$out" | awk '/per trajectory/ {print $4}')" "$target"
}
echo "| case (100 candidates, 31 points unless said) | instructions per trajectory | target |"
echo "|---|---:|---:|"
row "no obstacles" "<= 1,500" 100 50 150
row "20 obstacles + road, lazy (default)" "<= 3,500" 100 50 150 --obstacles 20
row "20 obstacles + road, every feasible candidate checked (check_all)" "<= 10,000" 100 20 60 --obstacles 20 --config "$here/check_all.yaml"
row "1000 candidates, 20 obstacles + road, check_all" "<= 10,000" 1000 4 12 --obstacles 20 --config "$here/check_all.yaml"
echo
echo "Pruning's worst case (a wall of 9 standing obstacles across the road: no candidate free, every one evaluated and checked):"
echo
echo "| case (336 candidates, both passes) | instructions per trajectory | |"
echo "|---|---:|---:|"
row "no free candidate, collision.prune (default)" "" 336 5 15 --wall
row "no free candidate, prune: false" "" 336 5 15 --wall --config "$here/no_prune.yaml"
