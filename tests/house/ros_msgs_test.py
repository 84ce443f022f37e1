#!/usr/bin/env python3
"""The ROS 2 interface package ros/rtplan_msgs says what the DDS build's IDL says: its .msg
files are what ros/generate_msgs.py writes from host/dds/idl/rtplan_msgs.idl today, its
CMakeLists.txt generates every one of them, and package.xml has the project's version.
Usage: ros_msgs_test.py ROOT"""
import filecmp
import os
import re
import subprocess
import sys
import tempfile

root = sys.argv[1]
pkg = os.path.join(root, "ros", "rtplan_msgs")
failures = []
with tempfile.TemporaryDirectory() as tmp:
    subprocess.run([sys.executable, os.path.join(root, "ros", "generate_msgs.py"),
                    os.path.join(root, "host", "dds", "idl", "rtplan_msgs.idl"), tmp], check=True)
    generated = sorted(os.listdir(tmp))
    committed = sorted(f for f in os.listdir(os.path.join(pkg, "msg")) if f.endswith(".msg"))
    if generated != committed:
        failures.append(f"msg files {committed} but the IDL has {generated}")
    for name in generated:
        if name in committed and not filecmp.cmp(os.path.join(tmp, name), os.path.join(pkg, "msg", name), shallow=False):
            failures.append(f"msg/{name} differs from what the IDL generates (run ros/generate_msgs.py)")
with open(os.path.join(pkg, "CMakeLists.txt")) as f:
    listed = sorted(os.path.basename(m) for m in re.findall(r'"(msg/\w+\.msg)"', f.read()))
if listed != generated:
    failures.append(f"CMakeLists.txt generates {listed}, the package has {generated}")
with open(os.path.join(root, "CMakeLists.txt")) as f:
    version = re.search(r"project\(rtplan VERSION ([0-9.]+)", f.read()).group(1)
with open(os.path.join(pkg, "package.xml")) as f:
    if f"<version>{version}</version>" not in f.read():
        failures.append(f"package.xml does not have the project's version {version}")
for msg in failures:
    print("FAIL:", msg)
if failures:
    sys.exit(1)
print(f"ros/rtplan_msgs: {len(generated)} messages, as the IDL says")
