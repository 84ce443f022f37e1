#!/bin/bash
# Builds the Debian packages of a build (cpack -G DEB), unpacks them into a throwaway root
# and uses them from there: the CLI (--version, plan), the Python module, and the -dev
# package through find_package with tests/consumer. Checks the package names and that the
# dependencies name the shared libraries the binaries need.
# Usage: deb_test.sh BUILD_DIR SOURCE_DIR WORKDIR
set -euo pipefail
build=$1 src=$2 work=$3
# Absolute paths: CMake resolves a relative prefix against the consumer's build folder.
work=$(realpath -m "$work")
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/out" >"$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; fail "cpack"; }
version=$(sed -n 's/^project(rtplan VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
for p in rtplan rtplan-dev python3-rtplan; do
  deb=$(ls "$work/out/${p}_${version}_"*.deb 2>/dev/null | head -1)
  [ -n "$deb" ] || fail "no package $p $version in $(ls "$work/out")"
  dpkg-deb -x "$deb" "$work/root"
  echo "$p: $(dpkg-deb -f "$deb" Depends)"
done
dpkg-deb -f "$work/out/rtplan_${version}_"*.deb Depends | grep -q libyaml-cpp || fail "rtplan does not depend on libyaml-cpp"
dpkg-deb -f "$work/out/python3-rtplan_${version}_"*.deb Depends | grep -q python3-numpy || fail "python3-rtplan lacks python3-numpy"
dpkg-deb -f "$work/out/python3-rtplan_${version}_"*.deb Recommends | grep -q python3-distributed || fail "python3-rtplan does not recommend python3-distributed"
root=$work/root/usr
[ "$("$root/bin/rtplan" --version)" = "rtplan $version" ] || fail "packaged rtplan --version"
"$root/bin/rtplan" plan --out "$work/plan" >/dev/null || fail "packaged rtplan plan"
[ -s "$work/plan/trajectory.json" ] || fail "packaged rtplan plan wrote no trajectory.json"
[ -f "$root/share/rtplan/scenarios/ZAM_Tjunction-1_42_T-1.xml" ] || fail "the shipped scenario is not packaged"
py=$(cd "$work" && PYTHONPATH="$root/lib/python3/dist-packages" /usr/bin/python3 -c \
  "import rtplan, rtplan.campaign; print(rtplan.__version__, rtplan.__file__)") || fail "import rtplan from the package"
case "$py" in "$version $root/lib/python3/dist-packages/"*) ;; *) fail "python3-rtplan: '$py'" ;; esac
cmake -S "$src/tests/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$root" \
  -DRTPLAN_EXAMPLES="$src/examples" >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "consumer against rtplan-dev"; }
cmake --build "$work/consumer" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "consumer build against rtplan-dev"; }
[ "$("$work/consumer/plan_one_cycle")" = "$("$build/bin/example_01_plan_one_cycle")" ] || fail "rtplan-dev plans differently"
echo "PASS: rtplan, rtplan-dev and python3-rtplan $version work from $work/root"
