#!/usr/bin/env python3
"""The table and plot of bench/wcet.sh: per recorded cycle, the instructions the Cortex-R52
executed (QEMU icount) and the time the simulation's own cycle took on this machine.

    bench/wcet_report.py OUT SET...

Reads OUT/replay/SET/*.{file,host,r52}; writes OUT/report.md and OUT/wcet.png, prints the
report. Exit 1 if a target's output differs from the host's, a replayed plan is not the
recorded one, or a run could not be replayed.
"""
import os
import re
import sys

R52_HZ = 800e6  # an assumed 800 MHz Cortex-R52 at one instruction per clock

CYCLE = re.compile(r"^cycle (\d+) step (-?\d+) status (\w+) candidates (\d+) feasible (\d+) evaluated (\d+) "
                   r"checks (\d+) narrow (\d+) road (\d+) obstacles (\d+) hash [0-9a-f]+ sim_ns (\d+) recorded (same|differs)$")
INSTR = re.compile(r"^instr cycle (\d+) plan (\d+)$")


def quantile(values, q):
    """The q-quantile of sorted `values` (linear interpolation, as numpy's default)."""
    if not values:
        return float("nan")
    pos = q * (len(values) - 1)
    lo = int(pos)
    hi = min(lo + 1, len(values) - 1)
    return values[lo] + (values[hi] - values[lo]) * (pos - lo)


def read_set(out, name):
    """Every cycle of set `name` as a dict, and the problems found."""
    folder = os.path.join(out, "replay", name)
    cycles, problems = [], []
    for entry in sorted(os.listdir(folder)):
        if not entry.endswith(".file"):
            continue
        stem = os.path.join(folder, entry[:-5])
        record = open(stem + ".file").read().strip()
        run = os.path.basename(os.path.dirname(record))
        target = open(stem + ".r52").read().splitlines() if os.path.exists(stem + ".r52") else []
        host = open(stem + ".host").read().splitlines() if os.path.exists(stem + ".host") else []
        if [l for l in target if not l.startswith("instr ")] != host:
            problems.append(f"{record}: the R52's output differs from the host's")
        if not host or not host[0].startswith("run ") or " init Ok" not in host[0]:
            problems.append(f"{record}: not replayed ({host[0] if host else 'no output'})")
            continue
        run = host[0].split()[1]
        instr = {}
        for line in target:
            m = INSTR.match(line)
            if m:
                instr[int(m.group(1))] = int(m.group(2))
        for line in host[1:]:
            m = CYCLE.match(line)
            if not m:
                problems.append(f"{record}: {line}")
                continue
            k = int(m.group(1))
            if m.group(12) != "same":
                problems.append(f"{record}: cycle {k}: the replayed plan is not the recorded one")
            cycles.append({"set": name, "run": run, "cycle": k, "step": int(m.group(2)), "status": m.group(3),
                           "candidates": int(m.group(4)), "feasible": int(m.group(5)), "evaluated": int(m.group(6)),
                           "checks": int(m.group(7)), "narrow": int(m.group(8)), "road": int(m.group(9)),
                           "obstacles": int(m.group(10)), "sim_us": int(m.group(11)) / 1e3,
                           "instr": instr.get(k)})
        if any(c["instr"] is None for c in cycles if c["run"] == run):
            problems.append(f"{record}: the R52 did not count every cycle")
    return cycles, problems


def distribution_rows(by_set):
    rows = ["| set | cycles | R52 median | p99 | p99.9 | max | host median | p99 | p99.9 | max |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for name, cycles in by_set.items():
        ms = sorted(c["instr"] / R52_HZ * 1e3 for c in cycles if c["instr"] is not None)
        us = sorted(c["sim_us"] for c in cycles)
        r = [f"{quantile(ms, q):.2f} ms" for q in (0.5, 0.99, 0.999, 1.0)]
        h = [f"{quantile(us, q):.0f} us" for q in (0.5, 0.99, 0.999, 1.0)]
        rows.append(f"| {name} | {len(cycles)} | " + " | ".join(r) + " | " + " | ".join(h) + " |")
    return rows


def worst_rows(cycles, n=10):
    rows = ["| R52 instructions | R52 ms | host us | set | run | step | status | candidates | evaluated | checked | narrow tests | road projections | obstacles |",
            "|---:|---:|---:|---|---|---:|---|---:|---:|---:|---:|---:|---:|"]
    for c in sorted((c for c in cycles if c["instr"] is not None), key=lambda c: -c["instr"])[:n]:
        rows.append(f"| {c['instr']:,} | {c['instr'] / R52_HZ * 1e3:.2f} | {c['sim_us']:.0f} | {c['set']} | {c['run']} | "
                    f"{c['step']} | {c['status']} | {c['candidates']} | {c['evaluated']} | {c['checks']} | "
                    f"{c['narrow']} | {c['road']} | {c['obstacles']} |")
    return rows


def write_worst(cycles, path, n=10):
    """The n most expensive cycles as rows of set, run, step (bench/record_worst.sh records them)."""
    with open(path, "w") as f:
        f.write("set\trun\tstep\tinstructions\n")
        for c in sorted((c for c in cycles if c["instr"] is not None), key=lambda c: -c["instr"])[:n]:
            f.write(f"{c['set']}\t{c['run']}\t{c['step']}\t{c['instr']}\n")


def plot(by_set, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    for name, cycles in by_set.items():
        ms = sorted(c["instr"] / R52_HZ * 1e3 for c in cycles if c["instr"] is not None)
        us = sorted(c["sim_us"] for c in cycles)
        n = len(ms)
        a.step(ms, [1 - i / n for i in range(n)], where="post", label=f"{name} ({n} cycles)")
        b.step(us, [1 - i / len(us) for i in range(len(us))], where="post", label=name)
    a.axvline(20, color="k", ls="--", lw=1)
    a.text(20, 0.5, " 20 ms", va="center")
    for ax, label in ((a, "Cortex-R52 estimate per cycle [ms] (instructions / 800 MHz)"), (b, "this machine, rtplan sim per cycle [us]")):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(label)
        ax.set_ylabel("share of cycles at least this long")
        ax.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=8)
    fig.suptitle("rtplan: every recorded cycle (make bench-wcet)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    out, sets = sys.argv[1], sys.argv[2:]
    by_set, problems = {}, []
    for name in sets:
        cycles, p = read_set(out, name)
        by_set[name] = cycles
        problems += p
    every = [c for cs in by_set.values() for c in cs]
    if len(by_set) > 1:
        by_set_all = dict(by_set, all=every)
    else:
        by_set_all = by_set
    lines = ["# Every recorded cycle on the Cortex-R52 (QEMU icount) and on this machine", "",
             "R52 ms: executed instructions at an assumed IPC of 1 on 800 MHz. host: the simulation's own cycle time.", ""]
    lines += distribution_rows(by_set_all) + ["", "The ten most expensive cycles on the R52:", ""] + worst_rows(every)
    lines += ["", f"{len(every)} cycles replayed; host and R52 outputs identical, every replayed plan the recorded one: "
              + ("yes" if not problems else f"NO ({len(problems)} problems)")]
    lines += [f"- {p}" for p in problems[:20]]
    report = "\n".join(lines) + "\n"
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write(report)
    print(report, end="")
    if every:
        write_worst(every, os.path.join(out, "worst.tsv"))
        plot(by_set, os.path.join(out, "wcet.png"))
        print(f"plot: {os.path.join(out, 'wcet.png')}")
    return 1 if problems or not every else 0


if __name__ == "__main__":
    sys.exit(main())
