sample:
  name: rtplan planning cycle
  description: The rtplan scene runner in a fixed-priority thread on an absolute schedule.
tests:
  sample.rtplan.planner_cycle:
    tags: rtplan
    harness: console
    harness_config:
      type: one_line
      regex:
        - "zephyr cycles [0-9]+, deadline misses [0-9]+, .*failures 0"
