"""Evaluation campaigns on a Dask cluster: every (scenario, configuration) pair as a task.

    python3 -m rtplan.campaign [--scheduler tcp://HOST:PORT] --out OUT
        [--config BASE.yaml] [--grid section.key=v1,v2 ...] [--resume] FILES...

Each task runs `rtplan sim` on one scenario file with one configuration on a worker, in a
temporary folder of the worker's own, and returns the run's files and summary rows; the
client (this process) writes them, each file atomically, so workers need no shared disk.
OUT/<id>/ holds one configuration's runs exactly as `rtplan sim --out OUT/<id> --config
OUT/<id>/config.yaml FILES` would write them (so `rtplan report OUT/c1 OUT/c0` compares two
configurations); OUT/summary.json and OUT/summary.csv hold every row with its
configuration, and OUT/campaign.json the configurations. A task whose worker dies is run
again by the scheduler on another worker; a finished pair's record (OUT/<id>/runs/) is
written last, so `--resume` reruns exactly the pairs without one. Without --scheduler the
campaign starts a local cluster of --jobs workers.
"""
import argparse
import itertools
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import uuid

EXIT_OK, EXIT_FAILED_TASKS, EXIT_BAD_INPUT, EXIT_OUTPUT, EXIT_INTERRUPTED = 0, 1, 2, 3, 130
#: The per-batch files of a `rtplan sim` output folder; everything else belongs to a run.
BATCH_FILES = ("summary.json", "summary.csv")


class CampaignError(Exception):
    """Bad input or output: the message says what and where; the exit code is in `code`."""

    def __init__(self, message, code=EXIT_BAD_INPUT):
        super().__init__(message)
        self.code = code


# --- what runs on a worker -----------------------------------------------------------

def run_task(task):
    """Runs `rtplan sim` on one scenario with one configuration in a temporary folder of
    the worker; returns {"rows", "files" (path below the output folder -> bytes), "worker"}.
    A scenario `rtplan sim` rejects is a row with outcome error, as in a batch; a failure of
    the tool itself (missing, crashed, output error) raises, so the pair gets no record."""
    worker = socket.gethostname()
    try:
        from distributed import get_worker
        worker = f"{get_worker().name} on {worker}"
    except (ImportError, ValueError):
        pass  # called outside a worker (a test, a debugger)
    cli = task["rtplan"] or os.environ.get("RTPLAN_CLI") or shutil.which("rtplan")
    if not cli:
        raise RuntimeError(f"worker on {worker}: no rtplan executable (install rtplan there or pass --rtplan PATH)")
    with tempfile.TemporaryDirectory(prefix="rtplan-task-") as tmp:
        # Named as the batch names it, so the run's folder and rows are named the same; an
        # interactive scenario (a folder) arrives as its files.
        folder = isinstance(task["content"], dict) or os.path.isdir(task["path"])
        scenario = os.path.join(tmp, task["name"] if folder else task["name"] + ".xml")
        if task["content"] is None:
            os.symlink(task["path"], scenario)
        elif folder:
            os.mkdir(scenario)
            for n, data in task["content"].items():
                with open(os.path.join(scenario, n), "wb") as f:
                    f.write(data)
        else:
            with open(scenario, "wb") as f:
                f.write(task["content"])
        config = os.path.join(tmp, "config.yaml")
        with open(config, "w", encoding="utf-8") as f:
            f.write(task["config_yaml"])
        out = os.path.join(tmp, "out")
        proc = subprocess.run([cli, "sim", "--quiet", "--out", out, "--config", config, "--traffic", task.get("traffic", "recorded"),
                               scenario],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, check=False)
        record = os.path.join(out, "runs", task["name"] + ".json")
        # 2: every run of the file is an error (a bad file); its rows still say why.
        if proc.returncode not in (0, 2) or not os.path.isfile(record):
            raise RuntimeError(f"worker on {worker}: rtplan sim {task['file']} exited with {proc.returncode}: "
                               f"{proc.stderr.strip()[-2000:]}")
        with open(record, encoding="utf-8") as f:
            rows = json.load(f)
        for r in rows:
            r["file"] = task["file"]
            r["message"] = r.get("message", "").replace(scenario, task["file"])
        files = {}
        for folder, _, names in os.walk(out):
            for n in names:
                rel = os.path.relpath(os.path.join(folder, n), out)
                if rel in BATCH_FILES or rel.split(os.sep)[0] == "runs":
                    continue
                with open(os.path.join(folder, n), "rb") as f:
                    files[rel] = f.read()
    return {"rows": rows, "files": files, "worker": worker}


# --- the campaign's plan ---------------------------------------------------------------

def run_names(files):
    """A name per file as `rtplan sim` gives it: the stem, and where stems repeat the stem
    and the FNV-1a hash of the path as given (host/cli/sim_command.cpp, run_names)."""
    stems = [os.path.basename(f.rstrip("/")) if os.path.isdir(f) else os.path.splitext(os.path.basename(f))[0] for f in files]
    names = []
    for f, stem in zip(files, stems):
        if stems.count(stem) == 1:
            names.append(stem)
            continue
        h = 2166136261
        for c in f.encode("utf-8"):
            h = ((h ^ c) * 16777619) & 0xFFFFFFFF
        names.append(f"{stem}.{h:08x}")
    return names


def parse_value(text, where):
    """A grid value: true / false, an integer or a real number (YAML's core schema)."""
    if text in ("true", "false"):
        return text == "true"
    if re.fullmatch(r"[-+]?[0-9]+", text):
        return int(text)
    try:
        return float(text)
    except ValueError:
        raise CampaignError(f"{where}: '{text}' is not true, false or a number") from None


def parse_grid(items):
    """[(key, [values])] of --grid KEY=V1,V2 options, in the order given."""
    grid = []
    for item in items:
        key, sep, values = item.partition("=")
        if not sep or "." not in key or not values:
            raise CampaignError(f"--grid {item}: expected section.key=value[,value...]")
        if any(key == k for k, _ in grid):
            raise CampaignError(f"--grid {key} is given twice")
        grid.append((key, [parse_value(v.strip(), f"--grid {key}") for v in values.split(",")]))
    return grid


def check_type(key, current, value):
    """A grid value of the field's own kind: a flag takes true / false, a count an integer,
    a real number a number (not a flag: true is not 1.0)."""
    if isinstance(current, bool):
        ok, kind = isinstance(value, bool), "true or false"
    elif isinstance(current, int):
        ok, kind = isinstance(value, int) and not isinstance(value, bool), "an integer"
    else:
        ok, kind = isinstance(value, (int, float)) and not isinstance(value, bool), "a number"
    if not ok:
        raise CampaignError(f"--grid {key}={json.dumps(value)}: {key} takes {kind}")


def configurations(base, grid):
    """Every combination of the grid's values on the base configuration, in order (the
    last key varies fastest): [{"id", "values", "yaml"}]; each one validated here, so a bad
    key or value stops the campaign before a task runs."""
    import rtplan  # the configuration's own code: its field names, types and checks

    combos = list(itertools.product(*[values for _, values in grid]))
    width = len(str(len(combos) - 1))
    out = []
    for i, combo in enumerate(combos):
        try:
            cfg = rtplan.PlannerConfig.from_yaml(base) if base else rtplan.PlannerConfig()
        except ValueError as e:
            raise CampaignError(f"--config {base}: {e}") from None
        values = {}
        for (key, _), value in zip(grid, combo):
            section, field = key.split(".", 1)
            try:
                current = getattr(getattr(cfg, section), field)
            except AttributeError as e:
                raise CampaignError(f"--grid {key}={json.dumps(value)}: {e}") from None
            check_type(key, current, value)
            try:
                setattr(getattr(cfg, section), field, value)
            except (AttributeError, TypeError, ValueError, RuntimeError) as e:
                raise CampaignError(f"--grid {key}={json.dumps(value)}: {e}") from None
            values[key] = getattr(getattr(cfg, section), field)  # as the field holds it (5 -> 5.0)
        cid = f"c{i:0{width}d}"
        try:
            cfg.validate()
        except ValueError as e:
            raise CampaignError(f"configuration {cid} ({settings_text(values)}): {e}") from None
        out.append({"id": cid, "values": values, "yaml": cfg.to_yaml()})
    return out


def settings_text(values):
    return ", ".join(f"{k}={json.dumps(v)}" for k, v in values.items()) or "the base configuration"


# --- output ------------------------------------------------------------------------------

def write_atomic(path, data):
    """Writes `data` (bytes or text) to `path` through a temporary file and a rename: a
    reader sees the old file or the new one, never a part."""
    folder = os.path.dirname(path) or "."
    try:
        os.makedirs(folder, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", dir=folder)
        with os.fdopen(fd, "wb") as f:
            f.write(data if isinstance(data, bytes) else data.encode("utf-8"))
        os.replace(tmp, path)
    except OSError as e:
        raise CampaignError(f"cannot write {path}: {e.strerror}", EXIT_OUTPUT) from None


def load_record(path, file):
    """The rows of a finished pair kept at `path` (None: not finished, or another file's)."""
    try:
        with open(path, encoding="utf-8") as f:
            rows = json.load(f)
    except (OSError, ValueError):
        return None
    ok = isinstance(rows, list) and rows and all(isinstance(r, dict) and r.get("file") == file for r in rows)
    return rows if ok else None


def prepare_output(out, configs, base, files, resume):
    """OUT/campaign.json and each configuration's folder with its config.yaml; on --resume
    a folder run with another configuration is an error, not a mix of two."""
    for c in configs:
        path = os.path.join(out, c["id"], "config.yaml")
        if resume and os.path.isfile(path):
            with open(path, encoding="utf-8") as f:
                if f.read() != c["yaml"]:
                    raise CampaignError(f"--resume: {path} is another configuration than {c['id']} "
                                        f"({settings_text(c['values'])}) now; use another --out")
        write_atomic(path, c["yaml"])
    manifest = {"base_config": base, "files": files,
                "configurations": [{"id": c["id"], "values": c["values"]} for c in configs]}
    write_atomic(os.path.join(out, "campaign.json"), json.dumps(manifest, indent=2) + "\n")


def write_summaries(out, configs, names, done):
    """Each configuration's summary.json / .csv (rows in file order, as `rtplan sim`), and
    OUT's of every row with its configuration and its run folder below OUT."""
    import rtplan

    every = []
    for ci, c in enumerate(configs):
        rows = [r for fi in range(len(names)) for r in done.get((ci, fi), [])]
        text_json, text_csv = rtplan.sim.summary_text(rows)
        write_atomic(os.path.join(out, c["id"], "summary.json"), text_json)
        write_atomic(os.path.join(out, c["id"], "summary.csv"), text_csv)
        for r in rows:
            every.append(dict(r, run_dir=c["id"] + "/" + r["run_dir"] if r.get("run_dir") else "",
                              config={"id": c["id"], "values": c["values"]}))
    text_json, text_csv = rtplan.sim.summary_text(every)
    write_atomic(os.path.join(out, "summary.json"), text_json)
    write_atomic(os.path.join(out, "summary.csv"), text_csv)
    return every


# --- the client ---------------------------------------------------------------------------

def connect(args):
    """A Client of --scheduler, or of a local cluster of --jobs single-threaded workers."""
    from distributed import Client, LocalCluster

    if args.scheduler:
        try:
            return Client(args.scheduler, timeout=args.connect_timeout)
        except (OSError, TimeoutError) as e:
            raise CampaignError(f"--scheduler {args.scheduler}: cannot connect: {e}") from None
    cluster = LocalCluster(n_workers=args.jobs, threads_per_worker=1, processes=False, dashboard_address=None)
    return Client(cluster)


def make_tasks(args, configs, names, done):
    """The pairs without a record, as task dicts (each file read once, shipped by value
    unless --files-on-workers)."""
    contents = {}
    tasks = {}
    for ci, c in enumerate(configs):
        for fi, (file, name) in enumerate(zip(args.files, names)):
            if (ci, fi) in done:
                continue
            if not args.files_on_workers and file not in contents:
                try:
                    if os.path.isdir(file):  # an interactive scenario: its files
                        contents[file] = {}
                        for n in sorted(os.listdir(file)):
                            if os.path.isfile(os.path.join(file, n)):
                                with open(os.path.join(file, n), "rb") as f:
                                    contents[file][n] = f.read()
                    else:
                        with open(file, "rb") as f:
                            contents[file] = f.read()
                except OSError as e:
                    raise CampaignError(f"{file}: {e.strerror}") from None
            tasks[(ci, fi)] = {"name": name, "file": file, "path": os.path.abspath(file),
                               "content": None if args.files_on_workers else contents[file],
                               "config_yaml": c["yaml"], "rtplan": args.rtplan, "traffic": args.traffic}
    return tasks


def keep_result(out, config_id, name, result):
    """Writes one finished pair: its run files, then its record (the mark of a finished pair)."""
    for rel, data in sorted(result["files"].items()):
        write_atomic(os.path.join(out, config_id, rel), data)
    write_atomic(os.path.join(out, config_id, "runs", name + ".json"), json.dumps(result["rows"], indent=2) + "\n")


def run_pairs(args, configs, names, done, tasks, say):
    """Submits `tasks` and keeps each result as it arrives; the failures' messages."""
    from distributed import as_completed

    if not tasks:
        return []
    client = connect(args)
    try:
        if __name__ != "__main__":
            import cloudpickle  # workers need not have this package: the task goes by value
            cloudpickle.register_pickle_by_value(sys.modules[__name__])
        keys = {}
        for pair, task in tasks.items():
            key = f"rtplan-{configs[pair[0]]['id']}-{task['name']}-{uuid.uuid4().hex[:8]}"
            keys[client.submit(run_task, task, key=key, pure=False)] = pair
        failures = []
        for n, future in enumerate(as_completed(list(keys)), 1):
            ci, fi = keys.pop(future)
            label = f"{configs[ci]['id']} {args.files[fi]}"
            try:
                result = future.result()
            except Exception as e:  # noqa: BLE001  (a task's failure, reported and left for --resume)
                failures.append(f"{label}: {type(e).__name__}: {e}")
                say(f"[{n}/{len(tasks)}] {label}: failed: {e}")
                continue
            keep_result(args.out, configs[ci]["id"], names[fi], result)
            done[(ci, fi)] = result["rows"]
            say(f"[{n}/{len(tasks)}] {label}: {result['rows'][0]['outcome']} ({result['worker']})")
        return failures
    finally:
        client.close()


def run_campaign(args):
    """The campaign of parsed `args`; its exit code (0 all pairs finished)."""
    # 1. Inputs: files, configurations, output folder.
    for f in args.files:
        if os.path.isdir(f) and args.traffic != "sumo":
            raise CampaignError(f"{f}: a folder (an interactive scenario runs with --traffic sumo)")
        if not os.path.isfile(f) and not os.path.isdir(f):
            raise CampaignError(f"{f}: no such scenario file")
    configs = configurations(args.config, parse_grid(args.grid))
    names = run_names(args.files)
    prepare_output(args.out, configs, args.config, args.files, args.resume)
    # 2. What a previous run finished (--resume), and the tasks for the rest.
    done = {}
    if args.resume:
        for ci, c in enumerate(configs):
            for fi, (file, name) in enumerate(zip(args.files, names)):
                rows = load_record(os.path.join(args.out, c["id"], "runs", name + ".json"), file)
                if rows is not None:
                    done[(ci, fi)] = rows
    tasks = make_tasks(args, configs, names, done)
    say = (lambda line: None) if args.quiet else (lambda line: print(line, file=sys.stderr, flush=True))
    say(f"rtplan.campaign: {len(configs)} configurations x {len(args.files)} files: "
        f"{len(done)} finished before, {len(tasks)} to run")
    # 3. The tasks, then the summaries of all that finished.
    started = time.monotonic()
    interrupted = False
    try:
        failures = run_pairs(args, configs, names, done, tasks, say)
    except KeyboardInterrupt:
        interrupted, failures = True, []
    every = write_summaries(args.out, configs, names, done)
    reached = sum(r["outcome"] == "goal_reached" for r in every)
    print(f"goal reached in {reached} of {len(every)} runs; {len(done)} of {len(configs) * len(names)} pairs finished "
          f"in {time.monotonic() - started:.1f} s; {args.out}/summary.json")
    if interrupted or failures:
        for f in failures:
            print(f"rtplan.campaign: {f}", file=sys.stderr)
        print(f"rtplan.campaign: {len(configs) * len(names) - len(done)} pairs not finished; the same command with "
              "--resume runs them", file=sys.stderr)
        return EXIT_INTERRUPTED if interrupted else EXIT_FAILED_TASKS
    return EXIT_OK


def parser():
    p = argparse.ArgumentParser(prog="python3 -m rtplan.campaign", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("files", nargs="+", metavar="FILES", help="CommonRoad scenario files (--traffic sumo: or interactive scenario folders)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--scheduler", help="address of a Dask scheduler (tcp://HOST:PORT); none: a local cluster")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="local cluster: workers (default: the CPUs)")
    p.add_argument("--config", help="base YAML planner configuration (default: the built-in one)")
    p.add_argument("--grid", action="append", default=[], metavar="KEY=V1,V2",
                   help="run every value of a configuration key (section.key); several --grid: every combination")
    p.add_argument("--rtplan", help="the rtplan executable on the workers (default: RTPLAN_CLI, else rtplan on PATH)")
    p.add_argument("--files-on-workers", action="store_true",
                   help="workers read the scenario files at their absolute paths (a shared or copied folder) "
                        "instead of getting them with the task")
    p.add_argument("--traffic", choices=["recorded", "sumo"], default="recorded",
                   help="the other vehicles: the files' records, or SUMO's (rtplan sim --traffic sumo; FILES may be "
                        "interactive scenario folders)")
    p.add_argument("--resume", action="store_true", help="run only the pairs without a record in OUT/<id>/runs/")
    p.add_argument("--connect-timeout", type=float, default=20.0, help="seconds to reach --scheduler")
    p.add_argument("--quiet", action="store_true", help="no line per finished pair on stderr")
    return p


def main(argv=None):
    args = parser().parse_args(argv)
    if args.jobs < 1:
        print("rtplan.campaign: --jobs must be at least 1", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        return run_campaign(args)
    except CampaignError as e:
        print(f"rtplan.campaign: {e}", file=sys.stderr)
        return e.code


if __name__ == "__main__":
    sys.exit(main())
