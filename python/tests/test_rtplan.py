"""pytest tests of the Python module (run by `make test` through ctest)."""
import json
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import rtplan

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("RTPLAN_CLI", os.path.join(ROOT, "build", "bin", "rtplan"))
TJUNCTION = os.path.join(ROOT, "scenarios", "ZAM_Tjunction-1_42_T-1.xml")


def default_plan(candidates=False):
    scene = rtplan.default_scene()
    config = rtplan.PlannerConfig()
    config.collision.check_all = True  # as `rtplan plan` does for its figure
    planner = rtplan.Planner(config, scene["reference_path"], scene["left"], scene["right"])
    obstacles = rtplan.default_obstacles(config.horizon.steps, config.horizon.dt)
    return planner.plan(scene["state"], obstacles=obstacles, desired_speed=scene["desired_speed"], candidates=candidates)


def test_plan_equals_the_cli_bit_for_bit(tmp_path):
    subprocess.run([CLI, "plan", "--out", str(tmp_path)], check=True, capture_output=True)
    with open(tmp_path / "trajectory.json") as f:
        cli = json.load(f)
    py = default_plan()
    assert py["status"] == rtplan.PlanStatus.Ok and cli["status"] == "Ok"
    assert py["selected"] == cli["selected"]
    assert py["candidate_count"] == cli["candidate_count"]
    assert py["feasible_count"] == cli["feasible_count"]
    traj = py["trajectory"]
    assert len(traj) == len(cli["trajectory"])
    for row, state in zip(traj, cli["trajectory"]):
        for field in ("t", "x", "y", "theta", "v", "a", "kappa", "s", "d"):
            assert float(row[field]) == state[field], field  # JSON keeps 17 digits: exact
    for term, value in cli["cost"].items():
        assert py["cost"][term] == value, term
    for reason, count in cli["rejections"].items():
        assert py["rejections"][reason] == count, reason


def test_candidates_come_as_arrays():
    r = default_plan(candidates=True)
    c = r["candidates"]
    assert c["xy"].shape == (r["candidate_count"], 31, 2)
    assert c["cost"].shape == (r["candidate_count"],)
    assert c["reason"][r["selected"]] == "None"
    assert np.isfinite(c["cost"][r["selected"]])


def test_a_work_budget_plans_with_what_it_reached():
    # The same BudgetConfig as the core's (docs/wcet.md): one candidate check, then the
    # cheapest free one among those checked, or the fallback; OverBudget counted.
    scene = rtplan.default_scene()
    obstacles = None
    results = []
    for checks in (None, 1):
        config = rtplan.PlannerConfig()
        if checks is not None:
            config.budget.enabled = True
            config.budget.checks = checks
        planner = rtplan.Planner(config, scene["reference_path"], scene["left"], scene["right"])
        obstacles = rtplan.default_obstacles(config.horizon.steps, config.horizon.dt)
        results.append(planner.plan(scene["state"], obstacles=obstacles, desired_speed=scene["desired_speed"]))
    free, budgeted = results
    assert free["status"] == rtplan.PlanStatus.Ok and free["rejections"]["OverBudget"] == 0
    assert budgeted["status"] in (rtplan.PlanStatus.BudgetExhausted, rtplan.PlanStatus.Fallback, rtplan.PlanStatus.Emergency)
    assert budgeted["rejections"]["OverBudget"] > 0


def test_config_fields_units_and_yaml_round_trip(tmp_path):
    config = rtplan.PlannerConfig()
    assert config.sampling.t_count == 6
    config.sampling.t_max = 4.0
    assert config.sampling.t_max == 4.0
    assert rtplan.PlannerConfig.units()["sampling.t_min"] == "s"
    assert "t_min" in dir(config.sampling)
    path = tmp_path / "c.yaml"
    path.write_text(config.to_yaml())
    assert rtplan.PlannerConfig.from_yaml(str(path)).sampling.t_max == 4.0


def test_yaml_dump_reads_back_whole_with_a_strict_reader():
    # PyYAML keeps the last of two equal keys: a section written twice loses fields.
    import yaml
    config = rtplan.PlannerConfig()
    config.collision.check_all = True
    config.reference.keep_curves = False
    text = config.to_yaml()
    data = yaml.safe_load(text)
    units = rtplan.PlannerConfig.units()
    assert sorted(f"{s}.{k}" for s, keys in data.items() for k in keys) == sorted(units)
    assert data["collision"]["check_all"] is True
    assert data["reference"]["keep_curves"] is False
    assert sum(1 for line in text.splitlines() if not line.startswith(" ")) == len(data)


def test_switches_take_booleans_and_no_desired_speed_means_the_configs():
    config = rtplan.PlannerConfig()
    assert config.pursuit.enabled is True
    with pytest.raises(TypeError, match="True or False"):
        config.pursuit.enabled = 1
    config.pursuit.enabled = False
    scene = rtplan.default_scene()
    planner = rtplan.Planner(config, scene["reference_path"], scene["left"], scene["right"])
    assert planner.plan(scene["state"])["pursuit"]["desired_speed"] == config.cost.desired_speed
    assert planner.plan(scene["state"], desired_speed=5.0)["pursuit"]["desired_speed"] == 5.0
    with pytest.raises(ValueError, match="desired_speed"):
        planner.plan(scene["state"], desired_speed=-1.0)


def test_bad_input_raises_with_the_core_message(tmp_path):
    scene = rtplan.default_scene()
    config = rtplan.PlannerConfig()
    with pytest.raises(ValueError, match="PathTooShort"):
        rtplan.Planner(config, np.zeros((1, 2)))
    with pytest.raises(ValueError, match=r"\(N, 2\)"):
        rtplan.Planner(config, np.zeros((5, 3)))
    with pytest.raises(AttributeError, match="no field 't_mni'"):
        config.sampling.t_mni = 1.0
    with pytest.raises(AttributeError, match="no section"):
        config.nonsense
    planner = rtplan.Planner(config, scene["reference_path"])
    with pytest.raises(ValueError, match="InvalidInput: ego.x/ego.y is not finite"):
        planner.plan((float("nan"), 0.0, 0.0, 10.0))
    with pytest.raises(ValueError, match="state lacks 'v'"):
        planner.plan({"x": 30.0, "y": 0.0, "theta": 0.0})
    # Before: pybind's "Unable to cast Python instance to C++ type" (a RuntimeError).
    for bad, name in ((None, "NoneType"), ("abc", "str"), (5, "int")):
        with pytest.raises(ValueError, match=r"state must be \(x, y, theta, v.*or a dict, not " + name):
            planner.plan(bad)
    with pytest.raises(ValueError, match=r"state\['v'\] is not a number"):
        planner.plan({"x": 30.0, "y": 0.0, "theta": 0.0, "v": "fast"})
    with pytest.raises(ValueError, match="kMaxObstacles"):
        planner.plan(scene["state"], obstacles=[{"x": 0.0, "y": 0.0}] * 1000)
    with pytest.raises(ValueError, match=r"prediction must be a \(K, 3\)"):
        planner.plan(scene["state"], obstacles=[{"x": 50.0, "y": 0.0, "prediction": np.zeros((3, 2))}])
    bad = tmp_path / "bad.yaml"
    bad.write_text("sampling:\n  t_count: -3\n")
    with pytest.raises(ValueError, match="bad.yaml"):
        rtplan.PlannerConfig.from_yaml(str(bad))
    with pytest.raises(ValueError, match="cannot open"):
        rtplan.commonroad.load(str(tmp_path / "missing.xml"))


def test_commonroad_route_on_degenerate_geometry_is_a_located_error():
    # A zero-length lanelet under the start killed the interpreter (SIGSEGV, issue 42).
    degenerate = os.path.join(ROOT, "tests", "fuzz", "corpus", "commonroad", "degenerate_zero_length.xml")
    with pytest.raises(ValueError, match="lanelet 1 only, which is degenerate"):
        rtplan.commonroad.route(degenerate, 0)


def test_commonroad_load_and_sim_run():
    sc = rtplan.commonroad.load(TJUNCTION)
    assert sc["dt"] == pytest.approx(0.1)
    assert len(sc["planning_problems"]) == 1 and sc["planning_problems"][0]["id"] == 60000
    assert len(sc["lanelets"]) > 0 and sc["lanelets"][0]["left"].shape[1] == 2
    rows = rtplan.sim.run(TJUNCTION)
    assert rows[0]["outcome"] == "goal_reached"
    for key in ("scenario", "planning_problem", "message", "steps", "time_to_goal_s", "min_obstacle_distance_m",
                "max_abs_lat_accel", "max_abs_jerk", "cycle_time_us_median", "cycle_time_us_max"):
        assert key in rows[0]
    assert "agents" not in rows[0]  # recorded traffic


def test_sim_run_with_agents_is_the_cli_run(tmp_path):
    """The module drives agents through the code `rtplan sim --agents` runs: the same rows."""
    rows = rtplan.sim.run(TJUNCTION, agents="all")
    assert [a["outcome"] for a in rows[0]["agents"]] == ["goal_reached"] * 5
    assert rows[0]["throughput"]["vehicles"] == 6
    assert len(rtplan.sim.run(TJUNCTION, agents=2)[0]["agents"]) == 2
    only = rtplan.sim.run(TJUNCTION, agents=[4, 424242])[0]["agents"]
    assert [a["id"] for a in only] == [4, 424242] and only[1]["driven"] is False
    with pytest.raises(ValueError, match="agents"):
        rtplan.sim.run(TJUNCTION, agents="some")
    cli = subprocess.run([CLI, "sim", "--quiet", "--agents", "all", "--out", str(tmp_path), TJUNCTION],
                         capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    with open(tmp_path / "summary.json", encoding="utf-8") as f:
        cli_rows = json.load(f)
    # inputs: the digest a batch's record carries for --resume; a Python run keeps no record.
    strip = lambda r: {k: v for k, v in r.items() if k not in ("cycle_time_us_median", "cycle_time_us_max", "throughput", "file", "inputs")}
    assert strip(rows[0]) == strip(cli_rows[0])


def test_planners_run_in_threads():
    # plan releases the GIL: planners in threads finish and agree with the sequential result.
    expected = default_plan()["trajectory"]
    results = [None] * 4

    def work(i):
        results[i] = default_plan()["trajectory"]

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert np.array_equal(r, expected)


def test_a_goal_region_steers_the_plan_into_it():
    scene = rtplan.default_scene()
    planner = rtplan.Planner(rtplan.PlannerConfig(), scene["reference_path"], scene["left"], scene["right"])
    free = planner.plan(scene["state"])
    assert free["cost"]["goal"] == 0.0
    s_now, v = free["trajectory"]["s"][0], scene["state"][3]
    # 0.7 to 1.3 m left of the path over the stretch the car covers in 2 to 3 s (as the C++ test).
    goal = {"slices": np.tile([0.7, 1.3], (40, 1)), "s0": s_now + 2.0 * v - 10.0, "ds": 1.0, "t_lo": 2.0, "t_hi": 3.0}
    r = planner.plan(scene["state"], goal=goal)
    assert r["cost"]["goal"] == 0.0
    d = r["trajectory"]["d"][20:31]
    assert np.any((d >= 0.7) & (d <= 1.3))
    assert not np.any((free["trajectory"]["d"][20:31] >= 0.7))
    # The planner steers to the goal itself (config.pursuit): near it, its offset.
    assert r["pursuit"]["lateral_target"] == pytest.approx(1.0)
    # A stop goal 30 m ahead without a time window: braked for at pursuit.stop_decel.
    stop = {"slices": np.tile([-0.5, 0.5], (9, 1)), "s0": s_now + 26.0, "ds": 1.0, "v_lo": 0.0, "v_hi": 0.1}
    p = planner.plan(scene["state"], desired_speed=10.0, goal=stop)["pursuit"]
    assert p["desired_speed"] == pytest.approx((2.0 * 1.5 * 30.0) ** 0.5)
    assert p["target"] is None
    with pytest.raises(ValueError, match="give both or neither"):
        planner.plan(scene["state"], goal=dict(stop, t_lo=0.0))
    with pytest.raises(ValueError, match="goal lacks 'ds'"):
        planner.plan(scene["state"], goal={"slices": [[0, 1]], "s0": 0.0, "t_lo": 0.0, "t_hi": 1.0})
    with pytest.raises(ValueError, match="d_lo/d_hi is not an interval"):
        planner.plan(scene["state"], goal=dict(goal, slices=[[1.0, 0.0]]))


def test_speed_limits_and_stop_lines_are_obeyed_as_in_the_cli():
    # The core's rules (docs/traffic_rules.md) through the module: the same plan() as rtplan sim.
    scene = rtplan.default_scene()
    config = rtplan.PlannerConfig()
    planner = rtplan.Planner(config, scene["reference_path"], scene["left"], scene["right"])
    state = scene["state"]
    free = planner.plan(state, desired_speed=12.0)
    s0 = free["trajectory"]["s"][0]
    assert free["rejections"]["SpeedLimit"] == 0 and free["rejections"]["StopLine"] == 0
    # 6 m/s from here on: every point of the plan within it (the car starts below it).
    slow_state = (state[0], state[1], state[2], 5.0)
    limited = planner.plan(slow_state, desired_speed=12.0, speed_limits=[[s0 - 5.0, s0 + 500.0, 6.0]])
    assert limited["status"] == rtplan.PlanStatus.Ok
    assert np.all(limited["trajectory"]["v"][1:] <= 6.0 + 1e-9)
    assert limited["pursuit"]["desired_speed"] == pytest.approx(6.0 - config.rules.speed_margin)
    assert np.max(planner.plan(slow_state, desired_speed=12.0)["trajectory"]["v"]) > 6.5  # without, it speeds up
    # A line 25 m ahead of the front, closed for the whole horizon: the front stays before it.
    half = 0.5 * config.vehicle.length
    line = s0 + half + 25.0
    stopped = planner.plan(slow_state, desired_speed=12.0, stop_lines=[[line, -0.025, 60.0]])
    assert np.all(stopped["trajectory"]["s"] + half <= line)
    assert stopped["rules_broken"] is False and stopped["stop_lines_passed"] == 0
    assert config.rules.break_to_avoid_collision is False  # a closed line is kept, even to avoid a hit
    assert config.rules.exceed_limit_to_avoid_collision is True  # a limit only to flee a follower
    # (K, 5): a limit on the band 2.5 m and more to the left binds a plan that stays near the
    # path no more than no limit does; on the band the car drives in, it binds as (K, 3) does.
    beside = planner.plan(slow_state, desired_speed=12.0, speed_limits=[[s0 - 5.0, s0 + 500.0, 6.0, 2.5, np.inf]])
    assert np.max(np.abs(beside["trajectory"]["d"])) < 2.5
    assert np.max(beside["trajectory"]["v"]) > 6.5
    own = planner.plan(slow_state, desired_speed=12.0, speed_limits=[[s0 - 5.0, s0 + 500.0, 6.0, -2.5, 2.5]])
    assert np.all(own["trajectory"]["v"][1:] <= 6.0 + 1e-9)
    with pytest.raises(ValueError, match="rules.speed_limits: not sorted by s_lo"):
        planner.plan(state, speed_limits=[[10.0, 20.0, 5.0], [0.0, 10.0, 5.0]])
    with pytest.raises(ValueError, match="two limits hold at one point"):
        planner.plan(state, speed_limits=[[0.0, 20.0, 5.0, -1.0, 1.0], [10.0, 30.0, 5.0, 0.5, 3.0]])
    with pytest.raises(ValueError, match=r"speed_limits must be a \(K, 3 or 5\) array"):
        planner.plan(state, speed_limits=[[0.0, 20.0, 5.0, 1.0]])
    with pytest.raises(ValueError, match=r"stop_lines must be a \(K, 3\) array"):
        planner.plan(state, stop_lines=[[1.0, 2.0]])


def test_one_planner_shared_by_threads_gives_each_call_its_own_result():
    # Issue 19: plan() releases the GIL; two threads on one Planner used to overwrite each
    # other's obstacles and output (status Ok with 0 or 5 points, positions off by 0.94 m).
    scene = rtplan.default_scene()
    config = rtplan.PlannerConfig()
    planner = rtplan.Planner(config, scene["reference_path"], scene["left"], scene["right"])
    obstacles = rtplan.default_obstacles(config.horizon.steps, config.horizon.dt)
    x, y, theta, v, a, kappa = scene["state"]
    states = [(x, y, theta, v + 0.5 * k, a, kappa) for k in range(4)]
    cases = [(s, obstacles if k % 2 else None) for k, s in enumerate(states)]
    expected = [planner.plan(s, obstacles=o)["trajectory"] for s, o in cases]
    wrong = []

    def work(offset):
        for n in range(150):
            k = (n + offset) % len(cases)
            got = planner.plan(cases[k][0], obstacles=cases[k][1])["trajectory"]
            if not np.array_equal(got, expected[k]):
                wrong.append(k)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert wrong == []


def test_example_script_draws_the_left_turn(tmp_path):
    out = tmp_path / "left_turn.png"
    subprocess.run([sys.executable, os.path.join(ROOT, "examples", "python_left_turn.py"), str(out)], check=True,
                   env=dict(os.environ, MPLBACKEND="Agg"), capture_output=True)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out.stat().st_size > 10000


def test_the_version_is_the_one_number_in_cmakelists():
    import pathlib
    import re
    text = (pathlib.Path(__file__).resolve().parents[2] / "CMakeLists.txt").read_text()
    expected = re.search(r"project\(rtplan VERSION ([0-9.]+)", text).group(1)
    assert rtplan.__version__ == expected
    cli = os.environ.get("RTPLAN_CLI")
    if cli:
        out = subprocess.run([cli, "--version"], capture_output=True, text=True, check=True).stdout.strip()
        assert out == f"rtplan {expected}"
