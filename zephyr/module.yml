# rtplan as a Zephyr module: add this repository to a west workspace (or to
# ZEPHYR_EXTRA_MODULES) and set CONFIG_RTPLAN=y. Paths are relative to the module root.
name: rtplan
build:
  cmake: zephyr
  kconfig: zephyr/Kconfig
samples:
  - zephyr/samples/planner_cycle
