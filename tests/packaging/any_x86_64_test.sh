#!/bin/bash
# The default build runs on any x86-64 (issue 20): the binary targets the baseline ISA and
# its AVX2 kernels are chosen at start-up. Under qemu-x86_64 -cpu Nehalem (no AVX) it must
# plan, simulate and benchmark, and give the same bytes as on this machine.
# Usage: any_x86_64_test.sh RTPLAN SCENARIO WORKDIR   (exit 77: no qemu-x86_64 here)
set -euo pipefail
bin=$1 scenario=$2 work=$3
command -v qemu-x86_64 >/dev/null || { echo "SKIPPED: no qemu-x86_64 (Debian's qemu-user)"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
old="qemu-x86_64 -cpu Nehalem"
"$bin" plan --out "$work/native/plan" >/dev/null
$old "$bin" plan --out "$work/nehalem/plan" >/dev/null
"$bin" sim --out "$work/native/sim" "$scenario" >/dev/null
$old "$bin" sim --out "$work/nehalem/sim" "$scenario" >/dev/null
n=0
while IFS= read -r f; do
  rel=${f#"$work/native/"}
  cmp "$f" "$work/nehalem/$rel" || { echo "FAIL: $rel differs between this CPU and Nehalem"; exit 1; }
  n=$((n + 1))
done < <(find "$work/native" -type f ! -name 'summary.csv' \( -name '*.csv' -o -name 'trajectory.json' -o -name 'candidates.json' -o -name 'solution.xml' \))
[ "$n" -ge 4 ] || { echo "FAIL: only $n files compared"; exit 1; }
$old "$bin" bench --trajectories 100 --cycles 20 >/dev/null
echo "Nehalem (no AVX): plan, sim and bench run; $n output files equal this machine's byte for byte"
