#!/bin/bash
# A translation unit built with other capacities than the core it links must not link (the
# profile symbol of rtplan/capacity.hpp); with the same capacities it links and runs.
# Usage: mixed_profile_test.sh CXX INCLUDE_DIR CORE_LIB CORE_SMALL_LIB WORKDIR SMALL_DEFINES...
set -euo pipefail
cxx=$1 inc=$2 core=$3 small=$4 work=$5; shift 5
small_flags=()
for d in "$@"; do small_flags+=("-D$d"); done
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
build() {  # output, library, then flags
  local out=$1 lib=$2; shift 2
  "$cxx" -std=c++20 -ffp-contract=off "$@" -I"$inc" "$here/mixed_profile_consumer.cpp" "$lib" -o "$work/$out" >"$work/$out.log" 2>&1
}
build host_on_host "$core" || { cat "$work/host_on_host.log"; echo "FAIL: a host-profile consumer does not link against the host core"; exit 1; }
"$work/host_on_host"
build small_on_small "$small" "${small_flags[@]}" || { cat "$work/small_on_small.log"; echo "FAIL: a small-profile consumer does not link against the small core"; exit 1; }
"$work/small_on_small"
if build small_on_host "$core" "${small_flags[@]}"; then echo "FAIL: a small-profile consumer linked against the host core"; exit 1; fi
grep -q "undefined reference to .rtplan_capacity_" "$work/small_on_host.log" || { cat "$work/small_on_host.log"; echo "FAIL: not the profile symbol"; exit 1; }
if build host_on_small "$small"; then echo "FAIL: a host-profile consumer linked against the small core"; exit 1; fi
echo "same profile: links and runs; mixed profiles: $(grep -o "undefined reference to .rtplan_capacity_[0-9_]*" "$work/small_on_host.log" | head -1)"
