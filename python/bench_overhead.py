"""Per-call overhead of the Python binding: the median time of planner.plan() from Python
against the median cycle of the C++ benchmark (`rtplan bench`) on the same scene and
configuration (the default scene without obstacles or road, 100 candidates = 4 x 5 x 5).

    PYTHONPATH=build/python python3 python/bench_overhead.py [build/bin/rtplan] [cycles]
"""
import statistics
import subprocess
import sys
import time

import rtplan

cli = sys.argv[1] if len(sys.argv) > 1 else "build/bin/rtplan"
cycles = int(sys.argv[2]) if len(sys.argv) > 2 else 3000

scene = rtplan.default_scene()
config = rtplan.PlannerConfig()
config.sampling.t_count, config.sampling.d_count, config.sampling.v_count = 4, 5, 5
planner = rtplan.Planner(config, scene["reference_path"])
state = scene["state"]
for _ in range(200):  # warm-up
    planner.plan(state, desired_speed=scene["desired_speed"])
samples = []
for _ in range(cycles):
    t0 = time.perf_counter_ns()
    planner.plan(state, desired_speed=scene["desired_speed"])
    samples.append((time.perf_counter_ns() - t0) * 1e-3)
py_median = statistics.median(samples)

out = subprocess.run([cli, "bench", "--trajectories", "100", "--cycles", str(cycles)], check=True,
                     capture_output=True, text=True).stdout
row = [l.split() for l in out.splitlines() if l.split() and l.split()[0] == "100"][0]
cpp_median = float(row[3])
print(f"python plan(): median {py_median:.2f} us over {cycles} calls")
print(f"C++ bench:     median {cpp_median:.2f} us over {cycles} cycles")
print(f"overhead per call: {py_median - cpp_median:.2f} us (median difference, one run)")
