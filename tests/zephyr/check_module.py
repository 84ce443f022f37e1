#!/usr/bin/python3
"""Checks rtplan's Zephyr module without Zephyr: module.yml against the schema, its paths,
the Kconfig tree (kconfiglib, with stand-ins for the Zephyr symbols it depends on) and the
sample's prj.conf against that tree. Usage: check_module.py REPO_ROOT"""
import os
import sys
import tempfile

import kconfiglib
import pykwalify.core
import yaml

root = os.path.abspath(sys.argv[1])
here = os.path.dirname(os.path.abspath(__file__))
failures = []

# 1. module.yml against the schema, and the paths it names.
with open(os.path.join(root, "zephyr/module.yml")) as f:
    meta = yaml.safe_load(f)
with open(os.path.join(here, "module_schema.yml")) as f:
    schema = yaml.safe_load(f)
pykwalify.core.Core(source_data=meta, schema_data=schema).validate(raise_exception=True)
build = meta.get("build", {})
if not os.path.isfile(os.path.join(root, build.get("cmake", "zephyr"), "CMakeLists.txt")):
    failures.append("build.cmake has no CMakeLists.txt")
if not os.path.isfile(os.path.join(root, build.get("kconfig", "zephyr/Kconfig"))):
    failures.append("build.kconfig does not exist")
for s in meta.get("samples", []):
    for f in ("CMakeLists.txt", "prj.conf", "sample.yaml", "src/main.cpp"):
        if not os.path.isfile(os.path.join(root, s, f)):
            failures.append(f"sample {s} lacks {f}")
print(f"module.yml: valid against the schema subset; name {meta.get('name')}")

# 2. The Kconfig tree: Zephyr's symbols that rtplan's Kconfig uses, as stand-ins.
stand_in = """
config CPP
	bool "C++"
config STD_CPP20
	bool "C++20"
config REQUIRES_FULL_LIBCPP
	bool
config FPU
	bool "FPU"
config MAIN_STACK_SIZE
	int "main stack"
	default 1024
config PRINTK
	bool "printk"
menu "modules"
source "%s"
endmenu
""" % os.path.join(root, build.get("kconfig", "zephyr/Kconfig"))
with tempfile.NamedTemporaryFile("w", suffix=".Kconfig", delete=False) as f:
    f.write(stand_in)
    top = f.name
kconf = kconfiglib.Kconfig(top, warn_to_stderr=False)
failures += [f"Kconfig warning: {w}" for w in kconf.warnings]
for sym in ("RTPLAN", "RTPLAN_EMBEDDED_PROFILE", "RTPLAN_DEFAULT_SCENE", "RTPLAN_CYCLE_PERIOD_MS", "RTPLAN_THREAD_PRIORITY"):
    if sym not in kconf.syms or not kconf.syms[sym].nodes:
        failures.append(f"Kconfig lacks {sym}")

# 3. The sample's prj.conf: every symbol exists and takes the value it asks for.
for s in meta.get("samples", []):
    conf = os.path.join(root, s, "prj.conf")
    kconf.load_config(conf)
    failures += [f"{conf}: {w}" for w in kconf.warnings]
    with open(conf) as f:
        for line in f:
            line = line.strip()
            if not line.startswith("CONFIG_"):
                continue
            name, value = line[len("CONFIG_"):].split("=", 1)
            sym = kconf.syms.get(name)
            if sym is None or not sym.nodes:
                failures.append(f"{conf}: CONFIG_{name} is not a symbol")
            elif sym.str_value != value:
                failures.append(f"{conf}: CONFIG_{name} is {sym.str_value}, not {value}")
os.unlink(top)
print("Kconfig: parsed with kconfiglib %s; prj.conf values taken" % kconfiglib.__version__ if hasattr(kconfiglib, "__version__") else "Kconfig: parsed with kconfiglib; prj.conf values taken")
if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
