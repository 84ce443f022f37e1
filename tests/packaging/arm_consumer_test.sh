#!/bin/bash
# The installed Arm core as a cross-compiling integrator uses it: install build-arm-r52 into a
# prefix, build tests/consumer with the Arm toolchain against it (find_package), run the
# program on QEMU (Cortex-R52 code, semihosting) and compare its output with the host
# build's example: the same plan, digit for digit.
# Usage: arm_consumer_test.sh ARM_BUILD_DIR HOST_EXAMPLE SOURCE_DIR WORKDIR
set -euo pipefail
arm_build=$1 host_example=$2 src=$3 work=$4
# Absolute paths: CMake resolves a relative prefix against the consumer's build folder.
work=$(realpath -m "$work")
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
cmake --install "$arm_build" --prefix "$work/prefix" >"$work/install.log" || fail "cmake --install $arm_build"
cmake -S "$src/tests/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  --toolchain "$src/cmake/arm-none-eabi.cmake" -DRTPLAN_ARM_CPU=cortex-r52 \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_FIND_ROOT_PATH="$work/prefix" -DRTPLAN_EXAMPLES="$src/examples" \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "the Arm consumer does not configure"; }
cmake --build "$work/consumer" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "the Arm consumer does not build"; }
timeout 300 qemu-system-arm -M virt -cpu max -kernel "$work/consumer/plan_one_cycle" -nographic -monitor none -nodefaults \
  -semihosting-config enable=on,target=native,chardev=sh0 -chardev "file,id=sh0,path=$work/target.txt" \
  || fail "the Arm consumer exited with $?: $(cat "$work/target.txt")"
"$host_example" >"$work/host.txt"
cmp -s "$work/target.txt" "$work/host.txt" || { diff "$work/target.txt" "$work/host.txt"; fail "Arm and host plans differ"; }
echo "installed Arm rtplan::core, cross-built consumer on QEMU: $(head -1 "$work/target.txt") (as on the host)"
