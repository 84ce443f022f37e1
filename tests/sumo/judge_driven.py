#!/usr/bin/python3
"""Judge every run of `rtplan sim --traffic sumo --out OUT` with the independent checker
against the drive as it happened: verify_run.py on each run's driven.xml and ego.csv (the
planning problem of its row). score_sim.py OUT OUT/*/driven.xml does the same where a file
has one planning problem and its benchmarkID is its name; this covers every row.
usage: judge_driven.py [--jobs N] CHECKER_DIR OUT   (writes OUT/driven_verdicts.txt; last
line: solved/rows, solved = rtplan says goal_reached and the checker agrees)"""
import json, os, subprocess, sys
from concurrent.futures import ThreadPoolExecutor

args = sys.argv[1:]
jobs = 1
if args[:1] == ['--jobs']:
    jobs, args = int(args[1]), args[2:]
checker, out = args
rows = json.load(open(os.path.join(out, 'summary.json')))


def judge(r):
    run = os.path.join(out, r.get('run_dir') or '')
    driven, ego = os.path.join(run, 'driven.xml'), os.path.join(run, 'ego.csv')
    if not r.get('run_dir') or not os.path.exists(driven):
        return f"{r['scenario']}\tpp={r['planning_problem']}\t{r['outcome']}\tno driven.xml", False, False
    cmd = ['/usr/bin/python3', os.path.join(checker, 'verify_run.py'), driven, ego, '--pp', str(r['planning_problem'])]
    try:
        ver = json.loads(subprocess.run(cmd, capture_output=True, text=True, timeout=600).stdout.strip().splitlines()[-1])
    except Exception as ex:  # the checker's own failure is a verdict of no
        ver = {'error': str(ex)}
    ok = (r['outcome'] == 'goal_reached' and ver.get('collision') is None and ver.get('offroad_steps', 1) == 0
          and ver.get('infeasible_steps', 1) == 0 and bool(ver.get('goal_reached')))
    return f"{r['scenario']}\tpp={r['planning_problem']}\t{r['outcome']}\tverified={'yes' if ok else 'no'}\t{json.dumps(ver)}", ok, \
        r['outcome'] == 'goal_reached' and not ok


with ThreadPoolExecutor(max_workers=max(1, jobs)) as ex:
    res = list(ex.map(judge, rows))
open(os.path.join(out, 'driven_verdicts.txt'), 'w').write('\n'.join(x[0] for x in res) + '\n')
print(f'claimed-but-refuted={sum(x[2] for x in res)}')
print(f'{sum(x[1] for x in res)}/{len(res)}')
