#!/bin/bash
# Installs the build into a temporary prefix and builds tests/consumer against it with
# find_package: the installed core plans what the in-tree example plans (the same output),
# the installed host library loads a scenario, the installed CLI and pkg-config file work.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR WORKDIR
set -euo pipefail
build=$1 src=$2 work=$3
# Absolute paths: CMake resolves a relative prefix against the consumer's build folder.
work=$(realpath -m "$work")
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" || fail "cmake --install"
cmake -S "$src/tests/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DRTPLAN_EXAMPLES="$src/examples" >"$work/configure.log" 2>&1 \
  || { cat "$work/configure.log"; fail "the consumer does not configure against the installed rtplan"; }
cmake --build "$work/consumer" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "the consumer does not build"; }
installed=$("$work/consumer/plan_one_cycle") || fail "the consumer's plan failed"
in_tree=$("$build/bin/example_01_plan_one_cycle")
[ "$installed" = "$in_tree" ] || fail "installed core plans differently: '$installed' vs '$in_tree'"
echo "consumer (installed rtplan::core): $(echo "$installed" | head -1)"
loaded=$("$work/consumer/load_scenario" "$src/scenarios/ZAM_Tjunction-1_42_T-1.xml") || fail "load_scenario failed"
echo "$loaded" | grep -q "ZAM_Tjunction-1_42_T-1: .* lanelets, 1 planning problems" || fail "load_scenario said '$loaded'"
echo "consumer (installed rtplan::host): $loaded"
goal=$("$work/consumer/goal_round_trip") || fail "goal_round_trip: $goal"
echo "consumer (installed rtplan::dds): $goal"
version=$("$work/prefix/bin/rtplan" --version)
expected=$(sed -n 's/^project(rtplan VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
[ "$version" = "rtplan $expected" ] || fail "installed rtplan --version says '$version', CMakeLists.txt $expected"
"$work/prefix/bin/rtplan" plan --out "$work/plan" >/dev/null || fail "installed rtplan plan"
[ -s "$work/plan/trajectory.json" ] || fail "installed rtplan plan wrote no trajectory.json"
# pkg-config: the core compiles and links from the .pc file alone.
flags=$(PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig" pkg-config --cflags --libs rtplan) || fail "pkg-config rtplan"
g++ -O2 "$src/examples/01_plan_one_cycle.cpp" $flags -o "$work/pc_example" || fail "build with pkg-config flags"
[ "$("$work/pc_example")" = "$in_tree" ] || fail "the pkg-config build plans differently"
# A consumer for another processor does not configure (the install records its target).
cat >"$work/toolchain.cmake" <<TC
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
TC
if command -v arm-none-eabi-g++ >/dev/null; then
  if cmake -S "$src/tests/consumer" -B "$work/consumer-arm" -DCMAKE_TOOLCHAIN_FILE="$work/toolchain.cmake" \
       -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_FIND_ROOT_PATH="$work/prefix" -DRTPLAN_EXAMPLES="$src/examples" \
       >"$work/arm.log" 2>&1; then
    fail "an Arm consumer configured against the x86-64 install"
  fi
  # CMake wraps the message at the path's length: read it as one line.
  message=$(tr -s ' \n' '  ' <"$work/arm.log")
  echo "$message" | grep -q "was built for x86_64; this project targets arm" || { cat "$work/arm.log"; fail "no message about the processor"; }
  echo "an Arm consumer is refused: $(echo "$message" | grep -o 'was built for [^;]*; this project targets [a-z0-9_]*' | head -1)"
fi
echo "PASS"
