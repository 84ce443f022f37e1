#!/usr/bin/env bash
# The module check passes on the repository and fails on broken copies of the module.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
check="/usr/bin/python3 $root/tests/zephyr/check_module.py"
$check "$root"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
broken() {  # name, then a command that breaks the copy in $tmp/m
  rm -rf "$tmp/m" && mkdir -p "$tmp/m" && cp -r "$root/zephyr" "$tmp/m/"
  (cd "$tmp/m" && eval "$2")
  if $check "$tmp/m" > "$tmp/log" 2>&1; then echo "FAIL: the check accepted $1"; exit 1; fi
  echo "rejected as expected: $1"
}
broken "a list where build.cmake needs a string" "sed -i 's/^  cmake: zephyr/  cmake: [zephyr]/' zephyr/module.yml"
broken "a kconfig path that does not exist" "sed -i 's|kconfig: zephyr/Kconfig|kconfig: zephyr/Kconfig.missing|' zephyr/module.yml"
broken "a prj.conf symbol the module does not define" "echo CONFIG_RTPLAN_NO_SUCH_OPTION=y >> zephyr/samples/planner_cycle/prj.conf"
broken "a Kconfig that references an unknown symbol" "sed -i 's/depends on CPP \&\& FPU/depends on CPP \&\& FPU \&\& NOT_A_ZEPHYR_SYMBOL/' zephyr/Kconfig"
