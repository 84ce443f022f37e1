#!/usr/bin/env bash
# The constructed worst case's instruction counts on the Cortex-R52 (docs/wcet.md) against the
# stored bounds in embedded/data/constructed_bounds.txt: a change that raises one fails.
#   embedded/check_constructed.sh SCENE_RUNNER_OUTPUT REPLAY.elf REPLAY_HOST OUT_DIR
# SCENE_RUNNER_OUTPUT: run_qemu.sh's target output of the embedded profile (its "constructed"
# lines); the host profile's case is planned here by the replay image and compared with the
# host build bit for bit.
set -euo pipefail
runner_txt=$1; elf=$2; host=$3; out=$4
bounds=$(dirname "$0")/data/constructed_bounds.txt
mkdir -p "$out"
host_cases=$(awk '$1 == "host" {print $2}' "$bounds" | tr '\n' ' ')
timeout 600 qemu-system-arm -M virt -cpu max -kernel "$elf" -append "-- $host_cases" -icount shift=0,align=off,sleep=off \
  -nographic -monitor none -nodefaults -semihosting-config enable=on,target=native,chardev=sh0 \
  -chardev "file,id=sh0,path=$out/constructed_r52.txt"
# shellcheck disable=SC2086
"$host" $host_cases > "$out/constructed_host.txt"
if ! grep -v '^instr ' "$out/constructed_r52.txt" | cmp -s - "$out/constructed_host.txt"; then
  echo "FAIL: the constructed case on the R52 and on the host differ"; diff <(grep -v '^instr ' "$out/constructed_r52.txt") "$out/constructed_host.txt"; exit 1
fi
status=0
while read -r profile label bound; do
  case $profile in host) file=$out/constructed_r52.txt; key="instr $label plan" ;; embedded) file=$runner_txt; key="instr ${label//_/ } plan" ;; *) continue ;; esac
  n=$(grep -F "$key " "$file" | awk '{for (i = 1; i <= NF; ++i) if ($i == "plan") print $(i + 1)}' | head -1)
  if [ -z "$n" ]; then echo "FAIL: no count for $profile $label"; status=1; continue; fi
  verdict=ok; [ "$n" -gt "$bound" ] && { verdict="ABOVE THE BOUND"; status=1; }
  printf '  constructed worst case, %-8s profile %-22s %11d instructions (bound %d) %7.2f ms at 800 MHz, IPC 1: %s\n' \
    "$profile" "$label" "$n" "$bound" "$(awk -v n="$n" 'BEGIN {print n / 800e3}')" "$verdict"
done < <(grep -v '^#' "$bounds")
exit $status
