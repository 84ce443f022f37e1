"""rtplan.campaign on a real Dask cluster: a dask-scheduler and two dask-worker processes on
127.0.0.1, started and stopped here; one worker is killed mid-campaign."""
import json
import os
import signal
import subprocess
import sys
import time

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("RTPLAN_CLI", os.path.join(ROOT, "build", "bin", "rtplan"))
TJUNCTION = os.path.join(ROOT, "scenarios", "ZAM_Tjunction-1_42_T-1.xml")
# Six files that are always there: the shipped scenario under five names (two of them the same
# name in two folders: the names get the path's hash, as in `rtplan sim`) and a broken file
# (an error row).
NAMES = ("a/ZAM_Tjunction-1_42_T-1", "b/ZAM_Tjunction-1_42_T-1", "c/left", "c/right", "c/straight")


@pytest.fixture
def files(tmp_path):
    out = []
    for name in NAMES:
        path = tmp_path / "scenarios" / (name + ".xml")
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(open(TJUNCTION, "rb").read())
        out.append(str(path))
    broken = tmp_path / "scenarios" / "c" / "broken.xml"
    broken.write_text("<commonRoad>not a scenario")
    return out[:3] + [str(broken)] + out[3:]


GRID = ["--grid", "sampling.t_max=5,4"]  # c0 is the default configuration: it must equal `rtplan sim`
TIMING = ("cycle_time_us_median", "cycle_time_us_max")  # wall-clock figures: differ run to run
RUN_FILES = ("ego.csv", "trace.csv", "solution.xml", "snapshot.svg", "replay.html")


def campaign(*args, **kw):
    return subprocess.run([sys.executable, "-m", "rtplan.campaign", "--rtplan", CLI, *args],
                          capture_output=True, text=True, timeout=300, **kw)


def rows_without_timing(path):
    with open(path, encoding="utf-8") as f:
        return [{k: v for k, v in r.items() if k not in TIMING} for r in json.load(f)]


def wait_for(predicate, seconds, what):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if predicate():
            return
        time.sleep(0.05)
    raise AssertionError(f"timed out waiting for {what}")


@pytest.fixture
def cluster(tmp_path):
    """A scheduler and two single-threaded workers without a nanny (a killed worker stays
    dead). The workers get no PYTHONPATH: the task goes by value, the package is not needed."""
    sched_file = tmp_path / "scheduler.json"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    procs = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", "0",
                               "--no-dashboard", "--scheduler-file", str(sched_file)],
                              env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        wait_for(sched_file.exists, 60, "the scheduler's file")
        wait_for(lambda: "address" in sched_file.read_text() and sched_file.read_text().endswith("}"), 10, "its address")
        address = json.loads(sched_file.read_text())["address"]
        for i in range(2):
            procs.append(subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1",
                                           "--no-nanny", "--no-dashboard", "--name", f"w{i}"],
                                          env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        from distributed import Client
        with Client(address, timeout=30) as c:
            c.wait_for_workers(2, timeout=60)
        yield address, procs[1:]
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()


def test_campaign_on_a_cluster_equals_rtplan_sim_and_survives_a_killed_worker(tmp_path, cluster, files):
    address, workers = cluster
    sim = tmp_path / "sim"
    ref = subprocess.run([CLI, "sim", "--quiet", "--jobs", "2", "--out", str(sim), *files], capture_output=True, text=True)
    assert ref.returncode == 0, ref.stderr
    out = tmp_path / "campaign"
    proc = subprocess.Popen([sys.executable, "-m", "rtplan.campaign", "--rtplan", CLI, "--scheduler", address,
                             "--out", str(out), *GRID, *files], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    # Kill one worker while it runs a pair, once two pairs are finished.
    records = lambda: sum(len(os.listdir(out / c / "runs")) for c in ("c0", "c1") if (out / c / "runs").is_dir())
    from distributed import Client
    with Client(address, timeout=30) as watcher:
        victim = next(a for a, w in watcher.scheduler_info()["workers"].items() if w["name"] == "w1")
        in_flight = []

        def ready():
            in_flight[:] = watcher.processing().get(victim, [])
            return proc.poll() is not None or (records() >= 2 and in_flight)
        wait_for(ready, 120, "two finished pairs and a pair on w1")
        assert proc.poll() is None, "the campaign ended before a worker could be killed: give it more work"
        os.kill(workers[1].pid, signal.SIGKILL)
        workers[1].wait(timeout=20)
    assert in_flight and all(k.startswith("rtplan-") for k in in_flight), in_flight
    stdout, stderr = proc.communicate(timeout=300)
    assert proc.returncode == 0, stderr
    assert "12 of 12 pairs finished" in stdout, stdout
    from rtplan.campaign import run_names
    file_of = dict(zip(run_names(files), files))
    for key in in_flight:  # rtplan-<config>-<run name>-<tag>: the pairs w1 had were run again on w0
        config, name = key.split("-", 2)[1], key.split("-", 2)[2].rsplit("-", 1)[0]
        assert any(line.startswith("[") and f" {config} {file_of[name]}: " in line and "(w0 on " in line
                   for line in stderr.splitlines()), (key, stderr)
    # The default configuration's folder is what `rtplan sim` writes, run file by run file.
    assert rows_without_timing(out / "c0" / "summary.json") == rows_without_timing(sim / "summary.json")
    with open(sim / "summary.json", encoding="utf-8") as f:
        run_dirs = [r["run_dir"] for r in json.load(f) if r["run_dir"]]
    assert len(run_dirs) == 5
    assert any("broken.xml" in r["message"] for r in rows_without_timing(out / "c0" / "summary.json"))  # named as given
    for d in run_dirs:
        for name in RUN_FILES:
            assert (out / "c0" / d / name).read_bytes() == (sim / d / name).read_bytes(), f"{d}/{name}"
    # OUT's summary: every row with its configuration and its run folder below OUT.
    every = rows_without_timing(out / "summary.json")
    assert [r["config"]["id"] for r in every] == ["c0"] * 6 + ["c1"] * 6
    assert {r["config"]["values"]["sampling.t_max"] for r in every} == {5.0, 4.0}
    assert all(r["run_dir"] == "" or r["run_dir"].startswith(r["config"]["id"] + "/") for r in every)
    assert open(out / "summary.csv", encoding="utf-8").readline().rstrip().endswith(",config")
    # The report reads it and names the configurations.
    rep = subprocess.run([CLI, "report", str(out)], capture_output=True, text=True)
    assert rep.returncode == 0, rep.stderr
    report = (out / "report.md").read_text()
    assert "| c1 | sampling.t_max = 4.0 |" in report, report

    # --resume (on a local cluster) runs only the pair whose record is gone, to the same result.
    victim = next(r for r in every if r["config"]["id"] == "c1" and r["run_dir"])
    os.remove(out / "c1" / "runs" / (victim["scenario"] + ".json"))
    os.remove(out / victim["run_dir"] / "ego.csv")
    again = campaign("--jobs", "1", "--out", str(out), "--resume", *GRID, *files)
    assert again.returncode == 0, again.stderr
    assert "11 finished before, 1 to run" in again.stderr, again.stderr
    assert rows_without_timing(out / "summary.json") == every
    assert (out / victim["run_dir"] / "ego.csv").is_file()


def test_resume_refuses_a_folder_of_another_configuration(tmp_path):
    out = tmp_path / "c"
    first = campaign("--jobs", "1", "--out", str(out), "--grid", "sampling.t_max=4.5", TJUNCTION)
    assert first.returncode == 0, first.stderr
    other = campaign("--jobs", "1", "--out", str(out), "--resume", "--grid", "sampling.t_max=4.0", TJUNCTION)
    assert other.returncode == 2
    assert "c0/config.yaml is another configuration" in other.stderr, other.stderr
    same = campaign("--jobs", "1", "--out", str(out), "--resume", "--grid", "sampling.t_max=4.5", TJUNCTION)
    assert same.returncode == 0 and "1 finished before, 0 to run" in same.stderr, same.stderr


@pytest.mark.parametrize("args, message", [
    (["--grid", "sampling.no_such_key=1"], "--grid sampling.no_such_key=1:"),
    (["--grid", "nosection.t_max=1"], "--grid nosection.t_max=1:"),
    (["--grid", "sampling.t_max=fast"], "--grid sampling.t_max: 'fast' is not true, false or a number"),
    (["--grid", "sampling.t_max"], "expected section.key=value"),
    (["--grid", "collision.check_all=1"], "--grid collision.check_all=1: collision.check_all takes true or false"),
    # Issue 42: 2.5 for a count ended in a traceback, true for a real number became 1.0.
    (["--grid", "sampling.t_count=2.5"], "--grid sampling.t_count=2.5: sampling.t_count takes an integer"),
    (["--grid", "sampling.t_max=true"], "--grid sampling.t_max=true: sampling.t_max takes a number"),
    (["--grid", "sampling.t_min=9"], "configuration c0 (sampling.t_min=9.0): InvalidConfig: sampling.t_max must be in [t_min, 60] s"),
    (["--config", "/nonexistent/base.yaml"], "--config /nonexistent/base.yaml:"),
    (["--scheduler", "tcp://127.0.0.1:9", "--connect-timeout", "2"], "--scheduler tcp://127.0.0.1:9: cannot connect"),
])
def test_bad_input_is_a_clear_error_before_any_task(tmp_path, args, message):
    r = campaign("--out", str(tmp_path / "o"), *args, TJUNCTION)
    assert r.returncode == 2, r.stderr
    assert message in r.stderr, r.stderr
    assert not (tmp_path / "o" / "summary.json").exists()


INTERACTIVE = os.path.join(ROOT, "..", "shared", "scenarios-interactive", "DEU_Cologne-63_5_I-1")


@pytest.mark.skipif(not os.path.isdir(INTERACTIVE) or subprocess.run([CLI, "sim", "--traffic", "sumo", "--help"],
                                                                      capture_output=True).returncode != 0,
                    reason="no interactive scenario or no rtplan")
def test_a_campaign_among_sumo_traffic_equals_rtplan_sim(tmp_path):
    """--traffic sumo: an interactive scenario folder (shipped to the worker as its files) and a
    converted CommonRoad file give the rows and files of `rtplan sim --traffic sumo`."""
    out = tmp_path / "camp"
    r = campaign("--jobs", "2", "--out", str(out), "--traffic", "sumo", INTERACTIVE, TJUNCTION)
    if "without SUMO" in r.stderr + r.stdout:
        pytest.skip("rtplan built without SUMO")
    assert r.returncode == 0, r.stderr
    s = subprocess.run([CLI, "sim", "--quiet", "--traffic", "sumo", "--out", str(tmp_path / "sim"), INTERACTIVE, TJUNCTION],
                       capture_output=True, text=True)
    assert s.returncode == 0, s.stderr + s.stdout
    timing = TIMING + ("traffic", "file", "message")
    strip = lambda rows: [{k: v for k, v in r.items() if k not in timing} for r in rows]
    with open(out / "c0" / "summary.json", encoding="utf-8") as f:
        mine = json.load(f)
    with open(tmp_path / "sim" / "summary.json", encoding="utf-8") as f:
        theirs = json.load(f)
    assert strip(mine) == strip(theirs)
    assert [r["outcome"] for r in mine] == ["goal_reached", "goal_reached"]
    assert all(r["traffic"]["simulator"] == "sumo" for r in mine)
    for r in mine:
        for name in ("ego.csv", "driven.xml"):
            assert (out / "c0" / r["run_dir"] / name).read_bytes() == (tmp_path / "sim" / r["run_dir"] / name).read_bytes(), name


def test_a_folder_needs_traffic_sumo(tmp_path):
    r = campaign("--out", str(tmp_path / "o"), TJUNCTION, str(tmp_path))
    assert r.returncode == 2 and "a folder (an interactive scenario runs with --traffic sumo)" in r.stderr, r.stderr


def test_a_missing_scenario_file_is_named(tmp_path):
    r = campaign("--out", str(tmp_path / "o"), TJUNCTION, str(tmp_path / "missing.xml"))
    assert r.returncode == 2 and f"{tmp_path / 'missing.xml'}: no such scenario file" in r.stderr, r.stderr


def test_run_names_are_those_of_rtplan_sim(tmp_path):
    """Two files of one name in two folders: the same names (stem and path hash) as the CLI."""
    from rtplan.campaign import run_names
    a, b = tmp_path / "a", tmp_path / "b"
    for d in (a, b):
        d.mkdir()
        (d / "x.xml").write_bytes(open(TJUNCTION, "rb").read())
    files = [str(a / "x.xml"), str(b / "x.xml")]
    r = subprocess.run([CLI, "sim", "--quiet", "--out", str(tmp_path / "s"), *files], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "s" / "summary.json", encoding="utf-8") as f:
        assert run_names(files) == [row["scenario"] for row in json.load(f)]
