#!/bin/bash
# rtplan vendored with add_subdirectory (tests/vendor): it configures with the tests, the
# Python module and the install rules off, builds the example against rtplan::core and
# plans what the in-tree example plans.
# Usage: vendor_test.sh SOURCE_DIR IN_TREE_EXAMPLE WORKDIR
set -euo pipefail
src=$1 example=$2 work=$3
# Absolute paths: CMake resolves a relative prefix against the consumer's build folder.
work=$(realpath -m "$work")
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
cmake -S "$src/tests/vendor" -B "$work" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRTPLAN_SOURCE="$src" \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "the vendoring project does not configure"; }
cmake --build "$work" --target plan_one_cycle >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "build"; }
[ ! -d "$work/rtplan/tests" ] || fail "a vendored build configured rtplan's tests"
[ "$("$work/plan_one_cycle")" = "$("$example")" ] || fail "the vendored core plans differently"
echo "PASS: vendored rtplan::core: $("$work/plan_one_cycle" | head -1)"
