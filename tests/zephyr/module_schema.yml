# The part of Zephyr's module.yml schema (METADATA_SCHEMA in zephyr/scripts/zephyr_module.py,
# a pykwalify schema) that covers the keys a module like rtplan uses: name, build (cmake,
# kconfig, depends, settings) and the sample and test lists. Written from that schema for
# this check; Zephyr's own file is the authority.
type: map
mapping:
  name:
    type: str
  build:
    type: map
    mapping:
      cmake:
        type: str
      kconfig:
        type: str
      cmake-ext:
        type: bool
      kconfig-ext:
        type: bool
      depends:
        type: seq
        sequence:
          - type: str
      settings:
        type: map
        mapping:
          board_root: {type: str}
          dts_root: {type: str}
          soc_root: {type: str}
          arch_root: {type: str}
          module_ext_root: {type: str}
          sca_root: {type: str}
  tests:
    type: seq
    sequence:
      - type: str
  samples:
    type: seq
    sequence:
      - type: str
  boards:
    type: seq
    sequence:
      - type: str
