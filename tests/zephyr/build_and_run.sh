#!/usr/bin/env bash
# `make zephyr`: builds the sample zephyr/samples/planner_cycle with Zephyr's own build system
# (CMake, Kconfig, devicetree; rtplan as ZEPHYR_EXTRA_MODULES) for two boards, checks both
# images as `make embedded` does, runs the Cortex-M33 image on Zephyr in QEMU and compares
# its plans with the host build's, bit for bit.
#   qemu_cortex_r5 (Cortex-R5F, double-precision FPU): configured, built, linked, checked.
#     Not run: Debian's QEMU has no machine for it (the board needs Xilinx's QEMU fork).
#   mps2_an521 (Cortex-M33; Zephyr 3.4 gives its CPU0 no FPU, so doubles are soft-float):
#     built, checked, run in qemu-system-arm -M mps2-an521, where the sample ends the
#     emulation itself (semihosting) with its outcome as exit status.
# The Zephyr tree: ZEPHYR_WORKSPACE (a folder with zephyr/ and modules/hal/cmsis/), else the
# tarball ZEPHYR_TARBALL, else ../shared/zephyr/*.tar.xz beside this checkout or beside the
# repository it was cloned from; a tarball is unpacked into BUILD_ROOT once.
# Usage: tests/zephyr/build_and_run.sh BUILD_ROOT HOST_RUNNER OUT_DIR
# With ZEPHYR_OPTIONAL=1 (make test) a missing tree is reported and skipped, not an error.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build_root=$(mkdir -p "$1" && cd "$1" && pwd)
host=$2
out=$3
mkdir -p "$out"
tarball_name=zephyr-3.4.99-trimmed.tar.xz

# 1. The Zephyr tree.
find_tarball() {
  local origin
  origin=$(git -C "$root" remote get-url origin 2>/dev/null || true)
  for t in "${ZEPHYR_TARBALL:-}" "$root/../shared/zephyr/$tarball_name" \
           ${origin:+"$origin/../shared/zephyr/$tarball_name"}; do
    if [ -n "$t" ] && [ -f "$t" ]; then echo "$t"; return; fi
  done
}
if [ -n "${ZEPHYR_WORKSPACE:-}" ]; then
  workspace=$ZEPHYR_WORKSPACE
else
  tarball=$(find_tarball)
  if [ -z "$tarball" ]; then
    msg="no Zephyr tree: set ZEPHYR_WORKSPACE=<folder with zephyr/ and modules/hal/cmsis/> or ZEPHYR_TARBALL=<$tarball_name> (looked for ../shared/zephyr/$tarball_name)"
    if [ "${ZEPHYR_OPTIONAL:-0}" = 1 ]; then echo "SKIPPED make zephyr: $msg"; exit 0; fi
    echo "error: $msg" >&2
    exit 1
  fi
  workspace=$build_root/workspace
  stamp="$(readlink -f "$tarball") $(stat -c '%s %Y' "$tarball")"
  if [ "$(cat "$workspace/.unpacked" 2>/dev/null || true)" != "$stamp" ]; then
    echo "unpacking $tarball into $workspace"
    rm -rf "$workspace" && mkdir -p "$workspace"
    tar -xJf "$tarball" -C "$workspace"
    echo "$stamp" > "$workspace/.unpacked"
  fi
fi
for d in zephyr modules/hal/cmsis; do
  [ -d "$workspace/$d" ] || { echo "error: $workspace has no $d/" >&2; exit 1; }
done
zephyr_version=$(awk '/^VERSION_MAJOR/ {a=$3} /^VERSION_MINOR/ {b=$3} /^PATCHLEVEL/ {c=$3} END {print a "." b "." c}' \
                 "$workspace/zephyr/VERSION")

# 2. Configure (again when the command changes) and build one board.
# The toolchain's newlib and its libstdc++ are Zephyr's "external" C and C++ libraries (with
# the cross-compile variant Zephyr 3.4 offers no picolibc); their multilib folder follows the
# board's -mcpu/-mfpu/-mfloat-abi.
build_board() {  # module root, build folder name, board, then the board's code-generation flags
  local module=$1 name=$2 board=$3; shift 3
  local b=$build_root/$name
  local multi inc_c inc_cxx
  multi=$(arm-none-eabi-gcc "$@" -print-multi-directory)
  inc_c=/usr/lib/arm-none-eabi/include
  inc_cxx=/usr/include/newlib/c++/$(arm-none-eabi-gcc -dumpversion)
  local args=(-GNinja -DBOARD="$board" -DSYSROOT_DIR=/usr/lib/arm-none-eabi "-DEXTRA_CFLAGS=-isystem$inc_c"
    "-DEXTRA_CXXFLAGS=-isystem$inc_cxx -isystem$inc_cxx/arm-none-eabi/$multi -isystem$inc_c"
    "-DTOOLCHAIN_LIBS=-L/usr/lib/arm-none-eabi/lib/$multi;-L/usr/lib/arm-none-eabi/newlib/$multi;m;c"
    -DCONFIG_STDOUT_CONSOLE=n -DCONFIG_STACK_USAGE=y -DEXTRA_CONF_FILE=qemu.conf
    -DZEPHYR_MODULES="$workspace/modules/hal/cmsis" -DZEPHYR_EXTRA_MODULES="$module"
    -S "$module/zephyr/samples/planner_cycle" -B "$b")
  if [ "$(cat "$b/.rtplan-cmake-args" 2>/dev/null || true)" != "${args[*]}" ]; then
    rm -rf "$b"
    echo "== $name: configure (Zephyr $zephyr_version, module $module)"
    cmake "${args[@]}" > "$out/$name.configure.log" 2>&1 || { tail -40 "$out/$name.configure.log"; exit 1; }
    echo "${args[*]}" > "$b/.rtplan-cmake-args"
  fi
  echo "== $name: build"
  ninja -C "$b" > "$out/$name.build.log" 2>&1 || { grep -E 'error|FAILED' "$out/$name.build.log" | head -40; exit 1; }
  # The linker's memory use (printed only when the image was linked again).
  awk '/^Memory region/ {f = 1} f && $2 != "0" && $2 != "0 GB" && NF > 2 {print "  " $0}' "$out/$name.build.log"
  # CONFIG_REQUIRES_FULL_LIBCPP is for the headers (<span>, <array>, <cmath>): nothing of the
  # C++ library may be linked.
  local members
  members=$(awk '/^Archive member included/ {f = 1} /^Discarded input/ {f = 0} f && /libstdc\+\+\.a\(/' "$b/zephyr/zephyr.map")
  if [ -n "$members" ]; then echo "FAIL: $board links members of libstdc++:"; echo "$members" | head; exit 1; fi
  echo "  nothing of libstdc++ linked (link map)"
}
# Debian's python3 with its yaml, pykwalify, packaging, pyelftools (a venv on PATH may lack them).
export PATH=/usr/bin:/bin:/usr/sbin:/sbin
export ZEPHYR_BASE=$workspace/zephyr ZEPHYR_TOOLCHAIN_VARIANT=cross-compile CROSS_COMPILE=/usr/bin/arm-none-eabi-

build_board "$root" qemu_cortex_r5 qemu_cortex_r5 -mcpu=cortex-r5 -mfpu=vfpv3-d16 -mfloat-abi=hard
bash "$root/embedded/check_image.sh" "$build_root/qemu_cortex_r5/zephyr/zephyr.elf" "$build_root/qemu_cortex_r5"
f64=$(arm-none-eabi-objdump -d "$build_root/qemu_cortex_r5/zephyr/zephyr.elf" | grep -cE '\sv(add|sub|mul|div|sqrt)\.f64\s' || true)
if [ "$f64" -eq 0 ]; then echo "FAIL: the qemu_cortex_r5 image has no double-precision FPU instructions"; exit 1; fi
echo "  $f64 double-precision FPU instructions (vadd/vsub/vmul/vdiv/vsqrt.f64)"
echo "qemu_cortex_r5: built and checked; not run (Debian's QEMU has no machine for this board)"

build_board "$root" mps2_an521 mps2_an521 -mcpu=cortex-m33 -mfloat-abi=soft
bash "$root/embedded/check_image.sh" --soft-double "$build_root/mps2_an521/zephyr/zephyr.elf" "$build_root/mps2_an521"

# 3. Run the M33 image. -icount shift=0: virtual time advances 1 ns per executed instruction,
# so the kernel's cycle counts are deterministic; sleep=off skips the idle time between
# releases.
console=$out/mps2_an521.console.txt
status=0
timeout 600 qemu-system-arm -M mps2-an521 -nographic -monitor none -icount shift=0,align=off,sleep=off \
  -semihosting-config enable=on,target=native -kernel "$build_root/mps2_an521/zephyr/zephyr.elf" \
  < /dev/null > "$console" 2>&1 || status=$?
tr -d '\r' < "$console" > "$console.tmp" && mv "$console.tmp" "$console"
if [ $status -ne 0 ]; then echo "FAIL: the Zephyr run exited with $status"; tail -20 "$console"; exit 1; fi
regex=$(/usr/bin/python3 -c 'import sys, yaml; d = yaml.safe_load(open(sys.argv[1]))
print(next(iter(d["tests"].values()))["harness_config"]["regex"][0])' "$root/zephyr/samples/planner_cycle/sample.yaml")
grep -qE "$regex" "$console" || { echo "FAIL: the console has no line matching sample.yaml's \"$regex\""; exit 1; }

# 4. The same scene runner on the host: every line but the counters', byte for byte.
"$host" > "$out/host.txt"
sed -n '/^rtplan embedded scene runner$/,/^failures /p' "$console" | grep -vE '^(cycles|zephyr) ' > "$out/mps2_an521.plans.txt"
if ! cmp -s "$out/mps2_an521.plans.txt" "$out/host.txt"; then
  echo "FAIL: Zephyr (mps2_an521) and host outputs differ:"
  diff "$out/mps2_an521.plans.txt" "$out/host.txt" | awk 'NR <= 20'
  exit 1
fi
hz=$(sed -n 's/^zephyr board .*, \([0-9]*\) hw cycles per second.*/\1/p' "$console")
echo "mps2_an521 (Cortex-M33) on Zephyr $zephyr_version in QEMU: $(grep -c ' hash ' "$out/host.txt") results bit-identical to the host build ($(grep -c '^supervisor .* hash ' "$out/host.txt") of them supervisor cycles)"
echo "  per plan, kernel hw cycles at $hz Hz (emulated time: QEMU -icount shift=0, not a real M33's speed):"
awk -v hz="$hz" '/^cycles .* (plan|supervisor) [0-9]/ {for (i = 1; i <= NF; ++i) if ($i == "plan" || ($i == "supervisor" && i > 2)) n = $(i + 1); sub(/ (plan|supervisor) [0-9].*/, ""); sub(/^cycles /, "");
     printf "    %-34s %9d cycles %8.2f ms\n", $0, n, n * 1000 / hz}' "$console"
grep -E '^zephyr (cycles|cycle .* missed)' "$console" | sed 's/^/  /'

# 5. The module as `rtplan-dev` installs it (share/rtplan/zephyr-module) builds the same image.
host_build=$(cd "$(dirname "$host")/.." && pwd)
rm -rf "$build_root/install"
cmake --install "$host_build" --component dev --prefix "$build_root/install" > "$out/install.log"
build_board "$build_root/install/share/rtplan/zephyr-module" installed_module mps2_an521 -mcpu=cortex-m33 -mfloat-abi=soft
for name in mps2_an521 installed_module; do
  arm-none-eabi-objcopy -O binary "$build_root/$name/zephyr/zephyr.elf" "$out/$name.bin"
done
if ! cmp -s "$out/mps2_an521.bin" "$out/installed_module.bin"; then
  echo "FAIL: the installed module's mps2_an521 image differs from the source tree's"; exit 1
fi
echo "installed module (share/rtplan/zephyr-module): the same mps2_an521 image, byte for byte"

echo "make zephyr: Zephyr $zephyr_version, qemu_cortex_r5 built and checked (not run); mps2_an521 run in QEMU, its $(grep -c ' hash ' "$out/host.txt") results equal the host build's bit for bit"
