#!/usr/bin/env bash
# Executed instructions per candidate trajectory, counted by callgrind as the difference
# between two runs of `rtplan bench --trajectories N` with different --cycles, divided by
# (extra cycles x N). Setup, init and printing cancel out in the difference.
#   bench/instructions.sh [N=100] [CYCLES_A=50] [CYCLES_B=150] [extra bench options, e.g. --obstacles 20]
set -euo pipefail
n=${1:-100}; a=${2:-50}; b=${3:-150}
shift $(( $# < 3 ? $# : 3 ))
extra=("$@")
bin=${RTPLAN_BIN:-build/bin/rtplan}
tmp=$(mktemp -d)
count() {
  valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.$1" "$bin" bench --trajectories "$n" --cycles "$1" "${extra[@]}" \
    >/dev/null 2>"$tmp/log.$1"
  awk '/^(summary|totals):/ && !done {print $2; done = 1}' "$tmp/cg.$1"
}
ia=$(count "$a")
ib=$(count "$b")
per_cycle=$(( (ib - ia) / (b - a) ))
echo "trajectories=$n ${extra[*]} cycles=$a:$ia cycles=$b:$ib instructions"
echo "instructions per cycle: $per_cycle"
awk -v c="$per_cycle" -v n="$n" 'BEGIN { printf "instructions per trajectory: %.0f\n", c / n }'
rm -rf "$tmp"
