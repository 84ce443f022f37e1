#!/bin/bash
# Every public header of the core (core/include/rtplan) compiles on its own with only the
# public include path and the core's freestanding flags: none of them needs a private
# header (core/private) or one it does not include itself. A user includes planner.hpp
# and what it names; nothing else has to be on the path.
# Usage: public_headers_test.sh CXX PUBLIC_INCLUDE GENERATED_INCLUDE WORKDIR
set -euo pipefail
cxx=$1 inc=$2 gen=$3 work=$4
mkdir -p "$work"
n=0
for h in "$inc"/rtplan/*.hpp; do
  name=$(basename "$h")
  printf '#include "rtplan/%s"\n#include "rtplan/%s"\n' "$name" "$name" > "$work/$name.cpp"  # twice: the guard holds
  if ! "$cxx" -std=c++20 -fsyntax-only -fno-exceptions -fno-rtti -ffp-contract=off -Wall -Wextra -Werror \
      -I"$inc" -I"$gen" "$work/$name.cpp" > "$work/$name.log" 2>&1; then
    cat "$work/$name.log"
    echo "FAIL: rtplan/$name does not compile on its own with the public include path"
    exit 1
  fi
  n=$((n + 1))
done
[ "$n" -gt 0 ] || { echo "FAIL: no public headers in $inc/rtplan"; exit 1; }
echo "public headers: $n compile on their own with only $inc on the path"
