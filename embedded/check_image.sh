#!/usr/bin/env bash
# Inspects a linked Arm image: fails if it contains heap, exception or soft-float double
# symbols; reports its sections' sizes and the largest stack frames (-fstack-usage).
# Usage: embedded/check_image.sh [--soft-double] IMAGE.elf BUILD_DIR
#   --soft-double: the core has no double-precision FPU (Cortex-M33), so the compiler's
#   soft-float double routines (__aeabi_d*) are expected; heap and exceptions stay forbidden.
set -euo pipefail
soft_double=0
if [ "${1:-}" = --soft-double ]; then soft_double=1; shift; fi
elf=$1
build=$2
forbidden='malloc|free|realloc|calloc|_Znwj|_Znaj|_ZdlPv|_ZdaPv|_ZdlPvj|_ZdaPvj|_ZnwjRKSt9nothrow_t|__cxa_throw|__cxa_allocate_exception'
checked="malloc free realloc calloc operator new/delete __cxa_throw __cxa_allocate_exception"
if [ $soft_double = 0 ]; then forbidden="$forbidden|__aeabi_d[a-z0-9_]*"; checked="$checked __aeabi_d*"; fi
found=$(arm-none-eabi-nm "$elf" | awk '{print $NF}' | grep -E "^($forbidden)\$" || true)
if [ -n "$found" ]; then
  echo "FAIL: $elf contains forbidden symbols:"; echo "$found" | sed 's/^/  /'
  exit 1
fi
what="heap, exception or soft-float double"
[ $soft_double = 1 ] && what="heap or exception"
echo "no $what symbols in $(basename "$elf") (checked: $checked)"
# Bare-metal images name their sections .text, .data, .bss; Zephyr's text, datas, bss, noinit.
arm-none-eabi-size -A "$elf" | awk '$1 ~ /^\.?(text|data|datas|bss|noinit|rodata)$/ {printf "  %-8s %8d bytes\n", $1, $2}'
echo "largest stack frames (bytes, per function, from -fstack-usage):"
# awk reads all of its input (head would close the pipe early: SIGPIPE under pipefail).
find "$build" -name '*.su' -exec cat {} + | sort -t$'\t' -k2,2nr | awk -F'\t' 'NR <= 5 {printf "  %6d %s %s\n", $2, $3, $1}'
