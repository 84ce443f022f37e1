#!/usr/bin/env python3
"""The include graph between the project's folders (issue 22): every quoted #include is
resolved to a file of the tree, and the edge from the including file's folder to the
included file's folder must be one docs/architecture.md allows (its "Folders and their
dependencies" table, between the include-graph markers). The allowed graph itself must
have no cycle. Usage: include_graph.py ROOT   |   include_graph.py --self-test
"""
import os
import re
import sys
import tempfile

# Folders as graph nodes: each host/ subfolder is one, the others by their top level.
NODES = ["core", "scene", "host/io", "host/config", "host/rt", "host/commonroad", "host/viz", "host/sim", "host/sim/transport",
         "host/bench", "host/dds", "host/cli", "python", "embedded", "zephyr", "examples"]
# Where a quoted include is looked for, after the including file's own folder.
INCLUDE_ROOTS = ["core/include", "core/private", "scene/include", "host", "embedded"]
# The core's private headers (core/private) may be included by these folders only: the
# core's sources and the scene (built with the core). Not by the core's public headers.
PRIVATE_ROOT = "core/private"
PRIVATE_USERS = ["core/src", "core/private", "scene/src"]
WHITE_BOX_TESTS = ["tests/unit", "tests/property"]  # tests of the core's internals
SOURCES = (".cpp", ".hpp", ".h", ".inc", ".c")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def node_of(rel):
    for n in sorted(NODES, key=len, reverse=True):
        if rel == n or rel.startswith(n + "/"):
            return n
    return None


def allowed_table(root):
    """{node: set of nodes it may include} from the table in docs/architecture.md."""
    text = open(os.path.join(root, "docs", "architecture.md"), encoding="utf-8").read()
    m = re.search(r"<!-- include-graph -->(.*?)<!-- /include-graph -->", text, re.S)
    if not m:
        sys.exit("include_graph: docs/architecture.md has no <!-- include-graph --> table")
    allowed = {}
    for line in m.group(1).splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 2 or not cells[0].startswith("`"):
            continue
        node = cells[0].strip("`")
        allowed[node] = set(re.findall(r"`([^`]+)`", cells[1]))
    unknown = (set(allowed) | set().union(*allowed.values())) - set(NODES)
    if unknown:
        sys.exit(f"include_graph: the table names folders this check does not know: {sorted(unknown)}")
    return allowed


def private_includes(root):
    """(file, include) for every include of a private core header from where it is not allowed."""
    out = []
    for top in NODES + ["tests"]:
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            rel_dir = os.path.relpath(dirpath, root).replace(os.sep, "/")
            if any(rel_dir == u or rel_dir.startswith(u + "/") for u in PRIVATE_USERS):
                continue
            if rel_dir in WHITE_BOX_TESTS:
                continue
            for f in files:
                if not f.endswith(SOURCES):
                    continue
                path = os.path.join(dirpath, f)
                for inc in INCLUDE.findall(open(path, encoding="utf-8", errors="replace").read()):
                    public = [os.path.join(dirpath, inc)] + [os.path.join(root, r, inc) for r in INCLUDE_ROOTS if r != PRIVATE_ROOT]
                    if not any(os.path.isfile(c) for c in public) and os.path.isfile(os.path.join(root, PRIVATE_ROOT, inc)):
                        out.append((os.path.relpath(path, root), inc))
    return out


def edges(root):
    """(from_node, to_node, file, include) for every include that crosses folders."""
    out = []
    for node in NODES:
        base = os.path.join(root, node)
        for dirpath, _, files in os.walk(base):
            for f in files:
                if not f.endswith(SOURCES):
                    continue
                path = os.path.join(dirpath, f)
                if node_of(os.path.relpath(path, root).replace(os.sep, "/")) != node:
                    continue  # a folder of its own inside this one (host/sim/transport in host/sim)
                for inc in INCLUDE.findall(open(path, encoding="utf-8", errors="replace").read()):
                    for cand in [os.path.join(dirpath, inc)] + [os.path.join(root, r, inc) for r in INCLUDE_ROOTS]:
                        if os.path.isfile(cand):
                            to = node_of(os.path.relpath(cand, root).replace(os.sep, "/"))
                            if to is not None and to != node:
                                out.append((node, to, os.path.relpath(path, root), inc))
                            break
    return out


def cycle(allowed):
    """A cycle of the allowed graph as a list of nodes, or None."""
    state = {}

    def visit(n, stack):
        state[n] = 1
        for m in sorted(allowed.get(n, ())):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m] if m in stack else [n, m]
            if state.get(m) is None:
                found = visit(m, stack + [m])
                if found:
                    return found
        state[n] = 2
        return None

    for n in sorted(allowed):
        if state.get(n) is None:
            found = visit(n, [n])
            if found:
                return found
    return None


def check(root):
    allowed = allowed_table(root)
    problems = []
    c = cycle(allowed)
    if c:
        problems.append("the allowed dependencies have a cycle: " + " -> ".join(c))
    for frm, to, path, inc in edges(root):
        if to not in allowed.get(frm, set()):
            problems.append(f'{path}: #include "{inc}" makes {frm} depend on {to}, which the table does not allow')
    for path, inc in private_includes(root):
        problems.append(f'{path}: #include "{inc}" is one of the core\'s private headers ({PRIVATE_ROOT}); '
                        f'only {", ".join(PRIVATE_USERS[::2] + WHITE_BOX_TESTS)} may include it')
    return problems


def self_test():
    """The check fails on a tree with a disallowed edge and on a table with a cycle."""
    with tempfile.TemporaryDirectory() as d:
        os.makedirs(os.path.join(d, "docs"))
        os.makedirs(os.path.join(d, "host", "viz"))
        os.makedirs(os.path.join(d, "host", "sim"))
        open(os.path.join(d, "host", "sim", "a.hpp"), "w").write('#include "viz/b.hpp"\n')
        open(os.path.join(d, "host", "viz", "b.hpp"), "w").write('#include "sim/a.hpp"\n')
        table = "<!-- include-graph -->\n| `host/sim` | `host/viz` |\n| `host/viz` | |\n<!-- /include-graph -->\n"
        open(os.path.join(d, "docs", "architecture.md"), "w").write(table)
        p = check(d)
        assert any("makes host/viz depend on host/sim" in x for x in p), p
        open(os.path.join(d, "docs", "architecture.md"), "w").write(table.replace("| `host/viz` | |", "| `host/viz` | `host/sim` |"))
        p = check(d)
        assert any("cycle" in x for x in p), p
        os.makedirs(os.path.join(d, "core", "private", "rtplan"))
        os.makedirs(os.path.join(d, "core", "include", "rtplan"))
        open(os.path.join(d, "core", "private", "rtplan", "inner.hpp"), "w").write("\n")
        open(os.path.join(d, "core", "include", "rtplan", "api.hpp"), "w").write('#include "rtplan/inner.hpp"\n')
        open(os.path.join(d, "host", "viz", "b.hpp"), "w").write('#include "rtplan/inner.hpp"\n')
        p = check(d)
        assert any("core/include/rtplan/api.hpp" in x and "private" in x for x in p), p
        assert any("host/viz/b.hpp" in x and "private" in x for x in p), p
    print("include_graph self-test: a disallowed include, a cyclic table and a private header included "
          "by a public one and by the host are all found")


if __name__ == "__main__":
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        sys.exit(0)
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    problems = check(root)
    for p in problems:
        print(p)
    if problems:
        sys.exit(1)
    print(f"include graph: {len(edges(root))} includes across folders, all allowed, no cycle")
