#!/usr/bin/env python3
"""Writes the ROS 2 interface package's .msg files (ros/rtplan_msgs/msg/) from the IDL the
DDS build uses (host/dds/idl/rtplan_msgs.idl), so both say the same: one source, the IDL.
Usage: generate_msgs.py IDL OUT_DIR   (the test house.ros_msgs_current compares its output
with the committed files)."""
import os
import re
import sys

SCALARS = {"double": "float64", "float": "float32", "boolean": "bool", "octet": "byte",
           "int8": "int8", "uint8": "uint8", "int16": "int16", "uint16": "uint16",
           "int32": "int32", "uint32": "uint32", "int64": "int64", "uint64": "uint64"}
STRUCT = re.compile(r"^\s*struct (\w+) \{\s*$")
FIELD = re.compile(r"^\s*(?P<type>sequence<[^>]+>|string<\d+>|[\w:]+)\s+(?P<name>\w+)(?:\[(?P<n>\d+)\])?;\s*(?://\s*(?P<c>.*))?$")


def ros_type(t):
    """The .msg spelling of an IDL type of package rtplan_msgs."""
    m = re.fullmatch(r"sequence<\s*([\w:]+)\s*(?:,\s*(\d+))?>", t)
    if m:
        return ros_type(m.group(1)) + (f"[<={m.group(2)}]" if m.group(2) else "[]")
    m = re.fullmatch(r"string<(\d+)>", t)
    if m:
        return f"string<={m.group(1)}"
    if t == "string":
        return "string"
    if t in SCALARS:
        return SCALARS[t]
    pkg, _, name = t.split("::")
    return name if pkg == "rtplan_msgs" else f"{pkg}/{name}"


def messages(idl_text):
    """{name: lines of its .msg} for every struct, with the IDL's comments."""
    out, current, pending = {}, None, []
    for line in idl_text.splitlines():
        stripped = line.strip()
        if current is None:
            m = STRUCT.match(line)
            if m:
                current = m.group(1)
                out[current] = [f"# {c}" for c in pending] + ([""] if pending else [])
                pending = []
            elif stripped.startswith("//"):
                pending.append(stripped[2:].strip())
            else:
                pending = []
            continue
        if stripped == "};":
            current = None
            continue
        if stripped.startswith("//"):
            out[current].append(f"#{stripped[2:]}")
            continue
        m = FIELD.match(line)
        if not m:
            sys.exit(f"generate_msgs.py: cannot read the IDL line {line!r}")
        t = ros_type(m.group("type")) + (f"[{m.group('n')}]" if m.group("n") else "")
        out[current].append(f"{t} {m.group('name')}" + (f"  # {m.group('c')}" if m.group("c") else ""))
    return out


def main():
    idl, out_dir = sys.argv[1], sys.argv[2]
    with open(idl) as f:
        text = f.read()
    os.makedirs(out_dir, exist_ok=True)
    for name, lines in messages(text).items():
        header = f"# rtplan_msgs/{name}: generated from host/dds/idl/rtplan_msgs.idl by ros/generate_msgs.py.\n"
        with open(os.path.join(out_dir, f"{name}.msg"), "w") as f:
            f.write(header + "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
