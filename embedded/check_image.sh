#!/usr/bin/env bash
# Inspects a linked Arm image: fails if it contains heap, exception or soft-float double
# symbols; reports .text/.data/.bss and the largest stack frames (-fstack-usage).
# Usage: embedded/check_image.sh IMAGE.elf BUILD_DIR
set -euo pipefail
elf=$1
build=$2
forbidden='^(malloc|free|realloc|calloc|_Znwj|_Znaj|_ZdlPv|_ZdaPv|_ZdlPvj|_ZdaPvj|_ZnwjRKSt9nothrow_t|__cxa_throw|__cxa_allocate_exception|__aeabi_d[a-z0-9_]*)$'
found=$(arm-none-eabi-nm "$elf" | awk '{print $NF}' | grep -E "$forbidden" || true)
if [ -n "$found" ]; then
  echo "FAIL: $elf contains forbidden symbols:"; echo "$found" | sed 's/^/  /'
  exit 1
fi
echo "no heap, exception or soft-float double symbols in $(basename "$elf") (checked: malloc free realloc calloc operator new/delete __cxa_throw __cxa_allocate_exception __aeabi_d*)"
arm-none-eabi-size -A "$elf" | awk '$1 ~ /^\.(text|data|bss|rodata)$/ {printf "  %-8s %8d bytes\n", $1, $2}'
echo "largest stack frames (bytes, per function, from -fstack-usage):"
# awk reads all of its input (head would close the pipe early: SIGPIPE under pipefail).
find "$build" -name '*.su' -exec cat {} + | sort -t$'\t' -k2,2nr | awk -F'\t' 'NR <= 5 {printf "  %6d %s %s\n", $2, $3, $1}'
