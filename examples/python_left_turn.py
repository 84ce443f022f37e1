"""Notebook-style example: plan the first cycle of the left-turn scenario from Python and
plot every candidate coloured by cost with matplotlib.

    PYTHONPATH=build/python python3 examples/python_left_turn.py out/left_turn.png
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import rtplan  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
scenario = os.path.join(ROOT, "scenarios", "ZAM_Tjunction-1_42_T-1.xml")
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "out", "left_turn.png")

# The closed loop runs the whole scenario; its summary row says how it ended.
summary = rtplan.sim.run(scenario)[0]
print(f"{summary['scenario']}: {summary['outcome']} after {summary['steps']} steps")

# One cycle by hand: the route's reference path and road boundaries, as the simulation
# builds them; more smoothing until the reference meets the curvature bound.
sc = rtplan.commonroad.load(scenario)
x0, y0, theta0, v0, a0 = sc["planning_problems"][0]["initial"]
route = rtplan.commonroad.route(scenario)
config = rtplan.PlannerConfig()
for smoothing in (2.0, 4.0, 8.0, 16.0):
    config.reference.smoothing_length = smoothing
    try:
        planner = rtplan.Planner(config, route["reference_path"], route["left"], route["right"])
        break
    except ValueError as error:  # e.g. "init: PathCurvatureTooHigh: ..."
        print(f"smoothing {smoothing} m: {error}")
result = planner.plan((x0, y0, theta0, v0, a0), candidates=True)
print(f"first cycle: {result['status'].name}, candidate {result['selected']} of {result['candidate_count']}")

fig, ax = plt.subplots(figsize=(9, 6))
for l in sc["lanelets"]:
    poly = np.vstack([l["left"], l["right"][::-1]])
    ax.fill(poly[:, 0], poly[:, 1], color="0.92", edgecolor="0.7", linewidth=0.5)
cost = result["candidates"]["cost"]
finite = np.isfinite(cost)
norm = plt.Normalize(cost[finite].min(), cost[finite].max()) if finite.any() else None
for xy, c in zip(result["candidates"]["xy"], cost):
    color = plt.cm.RdYlGn_r(norm(c)) if np.isfinite(c) else "0.6"
    ax.plot(xy[:, 0], xy[:, 1], color=color, linewidth=0.8)
t = result["trajectory"]
ax.plot(t["x"], t["y"], "k", linewidth=2.5, label="selected")
ax.plot(x0, y0, "o", color="tab:orange", label="ego")
ax.set_aspect("equal")
ax.set_xlim(x0 - 15, x0 + 45)
ax.set_ylim(y0 - 25, y0 + 25)
ax.set_title(f"{sc['name']}: candidates by cost (grey: rejected), selected in black")
ax.legend()
os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
fig.savefig(out, dpi=110)
print(f"wrote {out}")
