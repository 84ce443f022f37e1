#!/usr/bin/env bash
# Runs the scene runner on the emulated target and compares its output with the host's,
# byte for byte (lines with the target's instruction counts and stack figure excluded).
# Usage: embedded/run_qemu.sh r52|r5f IMAGE.elf HOST_RUNNER OUT_DIR
set -euo pipefail
cpu=$1
elf=$2
host=$3
out=$4
mkdir -p "$out"
target_txt="$out/target_$cpu.txt"
rm -f "$target_txt"
case $cpu in
  r52) machine=(-M virt -cpu max -kernel "$elf") ;;
  r5f) machine=(-M none -cpu cortex-r5f -m 32M -device "loader,file=$elf,cpu-num=0") ;;
  *) echo "unknown cpu $cpu" >&2; exit 2 ;;
esac
# A file chardev: a stdio one truncated the output when stdout was a pipe.
status=0
timeout 600 qemu-system-arm "${machine[@]}" -icount shift=0,align=off,sleep=off -nographic -monitor none -nodefaults \
  -semihosting-config enable=on,target=native,chardev=sh0 -chardev "file,id=sh0,path=$target_txt" || status=$?
"$host" > "$out/host.txt"
if [ $status -ne 0 ]; then echo "FAIL: the target program exited with $status"; cat "$target_txt"; exit 1; fi
if ! grep -vE '^(instr|target) ' "$target_txt" | cmp -s - "$out/host.txt"; then
  echo "FAIL: target ($cpu) and host outputs differ:"
  grep -vE '^(instr|target) ' "$target_txt" | diff - "$out/host.txt" | awk 'NR <= 20'
  exit 1
fi
echo "cortex-$cpu: $(grep -c ' hash ' "$out/host.txt") results bit-identical to the host build ($(grep -c '^supervisor .* hash ' "$out/host.txt") of them supervisor cycles)"
grep -E '^(instr|target) ' "$target_txt" | sed 's/^/  /'
if [ "$cpu" = r52 ]; then
  # An estimate, not a measurement: executed instructions at an assumed 1.0 instructions per
  # clock on an 800 MHz Cortex-R52 (an in-order dual-issue core; 0.5 would double the times).
  echo "  estimated time on an 800 MHz Cortex-R52 at an assumed IPC of 1.0:"
  awk '/^instr .* plan / && !/^instr supervisor/ {for (i = 1; i <= NF; ++i) if ($i == "plan") n = $(i + 1); sub(/ plan .*/, ""); sub(/^instr /, "");
       printf "    %-34s %8.3f ms\n", $0, n / 800e3}' "$target_txt"
fi
