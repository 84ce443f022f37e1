#!/usr/bin/env bash
# Browser test of replay.html in headless Chromium: load the page, step the slider (the
# page's #selftest mode does it as a person would), check that it drew, take a screenshot.
#   tests/browser/replay_test.sh RTPLAN_BIN SCENARIO.xml
set -euo pipefail
bin=$1; scenario=$2
name=$(basename "$scenario" .xml)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin" sim --out "$work/out" "$scenario" >/dev/null
page="$work/out/$name/replay.html"
[ -s "$page" ] || { echo "FAIL: no replay.html written"; exit 1; }
chrome() {
  timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$work/profile" "$@" 2>/dev/null
}
result=$(chrome --dump-dom "file://$page#selftest" | grep -o 'data-selftest="[^"]*"' || true)
echo "page reports: $result"
[[ "$result" == *'ok step='* ]] || { echo "FAIL: the page did not run its self-test"; exit 1; }
step=$(sed -E 's/.*step=([0-9]+).*/\1/' <<<"$result")
drawn=$(sed -E 's/.*drawn=([0-9]+).*/\1/' <<<"$result")
[ "$step" -gt 0 ] || { echo "FAIL: the slider did not move"; exit 1; }
[ "$drawn" -gt 10000 ] || { echo "FAIL: only $drawn pixels drawn"; exit 1; }
# The car in its own colour at the whole map's zoom, following it, and 4x closer: visible in
# each, and larger the closer the view.
read -r whole following close < <(sed -E 's/.*ego=([0-9]+)\/([0-9]+)\/([0-9]+).*/\1 \2 \3/' <<<"$result")
[ "$whole" -gt 0 ] || { echo "FAIL: the car is not visible at the whole map's zoom"; exit 1; }
[ "$following" -gt "$whole" ] || [ "$following" -ge 200 ] || { echo "FAIL: following, the car is $following pixels"; exit 1; }
[ "$close" -gt "$following" ] || { echo "FAIL: 4x closer the car is $close pixels, following $following"; exit 1; }
plotted=$(sed -E 's/.*plotted=([0-9]+).*/\1/' <<<"$result")
[ "$plotted" -gt 5000 ] || { echo "FAIL: the time plots drew $plotted pixels"; exit 1; }
# The goal area, the candidates (their toggles off change this many pixels), the obstacles'
# predictions (the same), and no script error.
field() { sed -E "s/.* $1=([0-9]+).*/\1/" <<<"$result"; }
goal=$(field goal); candidates=$(field candidates); predictions=$(field predictions); toggles=$(field toggles); errors=$(field errors)
[ "$goal" -gt 0 ] || { echo "FAIL: the goal area is not drawn"; exit 1; }
[ "$candidates" -gt 1000 ] || { echo "FAIL: the candidate toggles change $candidates pixels"; exit 1; }
[ "$predictions" -gt 0 ] || { echo "FAIL: the prediction toggle changes no pixel"; exit 1; }
[ "$toggles" -ge 4 ] || { echo "FAIL: $toggles toggles (feasible, a reason, predictions, goal at least)"; exit 1; }
[ "$errors" -eq 0 ] || { echo "FAIL: $errors script errors"; exit 1; }
chrome --window-size=1100,800 --screenshot="$work/replay.png" "file://$page#selftest" >/dev/null
size=$(stat -c %s "$work/replay.png")
[ "$size" -gt 20000 ] || { echo "FAIL: screenshot of $size bytes"; exit 1; }
echo "PASS: slider at step $step, $drawn pixels drawn, the car $whole / $following / $close pixels (map / following / 4x), $plotted in the time plots, goal $goal, candidates $candidates, predictions $predictions pixels, $toggles toggles, no script error, screenshot $size bytes"
