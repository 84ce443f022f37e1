#!/bin/bash
# `rtplan sim --traffic sumo` on CommonRoad's interactive scenarios (issue 41): every run
# reaches its goal among SUMO's vehicles, the independent checker agrees on driven.xml (the
# drive as it happened), the files are the same with --jobs 1 and --jobs 2, and bad input is
# refused with a message.
# usage: interactive_test.sh RTPLAN INTERACTIVE_DIR CHECKER_DIR
set -u
rtplan=$1 scenarios=$2 checker=$3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
[ -d "$scenarios" ] && [ -d "$checker" ] || { echo "SKIP: no interactive scenarios at $scenarios or no checker at $checker"; exit 0; }

"$rtplan" sim --traffic sumo --jobs 2 --quiet --out "$out/a" "$scenarios"/*/ > "$out/a.txt" || fail "sim exit $?: $(cat "$out/a.txt")"
grep -q "goal reached in 4 of 4 runs" "$out/a.txt" || fail "not every goal reached: $(cat "$out/a.txt")"
grep -q "sumo seed 369: " "$out/a.txt" || fail "no traffic line: $(cat "$out/a.txt")"
"$rtplan" sim --traffic sumo --jobs 1 --quiet --out "$out/b" "$scenarios"/*/ > "$out/b.txt" || fail "sim --jobs 1 exit $?"
for d in "$out"/a/DEU*/; do
  n=$(basename "$d")
  for f in ego.csv trace.csv driven.xml solution.xml; do
    [ -s "$d/$f" ] || fail "$n/$f missing"
    cmp -s "$d/$f" "$out/b/$n/$f" || fail "$n/$f differs between --jobs 2 and --jobs 1"
  done
done
# The checker judges the ego against the vehicles as they drove.
/usr/bin/python3 "$checker/score_sim.py" "$out/a" "$out"/a/*/driven.xml > "$out/score.txt" || fail "score_sim: $(cat "$out/score.txt")"
[ "$(tail -1 "$out/score.txt")" = "4/4" ] || fail "checker: $(cat "$out/a/verdicts.txt")"
grep -q "claimed-but-refuted=0" "$out/score.txt" || fail "a claim refuted: $(cat "$out/a/verdicts.txt")"
# --resume takes the kept rows.
"$rtplan" sim --traffic sumo --resume --quiet --out "$out/a" "$scenarios"/*/ > "$out/r.txt" || fail "resume exit $?"
grep -q "goal reached in 4 of 4 runs" "$out/r.txt" || fail "resume: $(cat "$out/r.txt")"
# Bad input: a folder that is no interactive scenario, options that do not go with it.
mkdir -p "$out/empty"
"$rtplan" sim --traffic sumo --quiet --out "$out/c" "$out/empty" > "$out/c.txt" 2>&1
[ $? -eq 2 ] || fail "an empty folder as an interactive scenario: exit not 2"
grep -q "one \*.cr.xml file, this one has 0" "$out/c.txt" || fail "empty folder: $(cat "$out/c.txt")"
"$rtplan" sim --traffic sumo --agents all --out "$out/d" "$scenarios/DEU_Aachen-2_1_I-1" > "$out/d.txt" 2>&1
[ $? -eq 2 ] && grep -q "no --agents" "$out/d.txt" || fail "--agents with sumo: $(cat "$out/d.txt")"
echo "ok: 4 interactive runs, goal reached and verified, identical across --jobs"
