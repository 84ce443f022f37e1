sample:
  name: rtplan planning cycle
  description: The rtplan planner in a fixed-priority thread, one plan per period.
tests:
  sample.rtplan.planner_cycle:
    tags: rtplan
    filter: CONFIG_FPU
    harness: console
    harness_config:
      type: one_line
      regex:
        - "rtplan cycle .* status Ok"
