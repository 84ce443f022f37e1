#include "viz/replay_page.hpp"

namespace rtplan::host {

// The page: the map (canvas "view"), the toggles, the time plots (canvas "plots"); the data
// replaces %DATA%, the title %TITLE%. Colours the self-test counts are exact fills: the
// car's #f0a030 and the goal's #bfe8bf.
const char* replay_page_template() {
  return R"HTML(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>rtplan replay: %TITLE%</title>
<style>body{font-family:sans-serif;margin:12px}canvas{border:1px solid #999;background:#fff}#bar,#toggles{margin:6px 0}
#toggles label{margin-right:10px;white-space:nowrap}.sw{display:inline-block;width:10px;height:10px;margin:0 3px}</style>
</head><body>
<h3>%TITLE%</h3>
<div id="bar"><button id="play">Play</button> <input id="slider" type="range" min="0" value="0" style="width:600px">
<label><input id="follow" type="checkbox" checked> follow the car</label> <span id="label"></span></div>
<div id="toggles"></div><div id="counts"></div>
<canvas id="view" width="1000" height="640"></canvas><br>
<canvas id="plots" width="1000" height="470"></canvas>
<p>Gray: lanelets; light green: the goal; blue: obstacles, dashed purple their predicted path over the
plan's horizon; green: agents of a multi-agent run (their own planners), with their plans; orange: ego footprint; black: chosen trajectory; green to red: feasible candidates
by cost; other colours: rejected candidates by reason, light grey: pruned ones (not evaluated; toggles above, with the run's counts;
under them the current cycle's); dots at stop lines: the traffic lights' colour at the step. Wheel: zoom; drag: pan; F: the whole map; C: follow the car.
Under it, over time: the cycle's status (green Ok, orange Fallback, red Emergency or an error),
speed (dashed: desired; dotted red: the posted limit at the car; green: the goal's speed interval and time window), longitudinal
acceleration, jerk, lateral acceleration and curvature, with their limits in red, and the
chosen candidate's weighted cost terms (log10(1 + w J)); the gray line is the slider's step.</p>
<script>
let errors = 0;
window.addEventListener('error', () => { errors++; });
const D = %DATA%;
const cv = document.getElementById('view'), g = cv.getContext('2d');
const slider = document.getElementById('slider'), label = document.getElementById('label');
slider.max = D.ego.length - 1;
let xs = [], ys = [];
D.lanelets.forEach(l => l.forEach(p => { xs.push(p[0]); ys.push(p[1]); }));
D.ego.forEach(e => { xs.push(e[1]); ys.push(e[2]); });
const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
// The view: a centre [m] and a scale [px/m]. Following the car (the default) centres it at
// 8 px/m or more, so a 400 m map does not shrink it to a few pixels.
const fitScale = Math.min((cv.width - 20) / (x1 - x0 || 1), (cv.height - 20) / (y1 - y0 || 1));
const view = {follow: true, scale: Math.max(fitScale, 8), cx: D.ego[0][1], cy: D.ego[0][2]};
const followBox = document.getElementById('follow');
const P = p => [cv.width / 2 + (p[0] - view.cx) * view.scale, cv.height / 2 - (p[1] - view.cy) * view.scale];
function fit() { view.follow = false; view.scale = fitScale; view.cx = (x0 + x1) / 2; view.cy = (y0 + y1) / 2; }
function poly(pts, fill, stroke, close) {
  if (!pts.length) return;
  g.beginPath(); const a = P(pts[0]); g.moveTo(a[0], a[1]);
  for (let i = 1; i < pts.length; i++) { const b = P(pts[i]); g.lineTo(b[0], b[1]); }
  if (close) g.closePath();
  if (fill) { g.fillStyle = fill; g.fill(); }
  if (stroke) { g.strokeStyle = stroke; g.stroke(); }
}
function colour(t) { return `rgb(${Math.round(40 + 200 * t)},${Math.round(190 - 150 * t)},40)`; }
// Rejected candidates by reason, by name (D.reason_names gives RejectReason's values; 0 is feasible).
const byName = {OutsidePath: '#9a7d0a', Velocity: '#7d3c98', Acceleration: '#c0397f', Curvature: '#17a589',
  CurvatureRate: '#5d8c1e', YawRate: '#ca6f1e', Collision: '#a93226', OffRoad: '#2e86c1', SpeedLimit: '#1a5276',
  StopLine: '#e67e22', Pruned: '#c8c8c8'};
const reasonColour = D.reason_names.map((n, i) => i ? byName[n] || '#808080' : '');
const shown = {feasible: true, predictions: true, goal: true, plans: true};
const agents = new Map(D.agents.map(a => [a.id, a]));
const runCount = D.reason_names.map(() => 0);
D.reasons.forEach(c => c.forEach(r => runCount[r]++));
const toggles = document.getElementById('toggles');
function toggle(key, text, swatch) {
  const l = document.createElement('label'), b = document.createElement('input');
  b.type = 'checkbox'; b.checked = true; b.dataset.key = key;
  b.addEventListener('change', () => { shown[key] = b.checked; draw(+slider.value); });
  l.appendChild(b);
  if (swatch) { const s = document.createElement('span'); s.className = 'sw'; s.style.background = swatch; l.appendChild(s); }
  l.appendChild(document.createTextNode(text)); toggles.appendChild(l);
}
toggle('feasible', `feasible (${runCount[0]})`, colour(0));
D.reason_names.forEach((n, i) => { if (i && runCount[i]) { shown[n] = true; toggle(n, `${n} (${runCount[i]})`, reasonColour[i]); } });
toggle('predictions', 'obstacle predictions', '#8e44ad');
toggle('goal', 'goal', '#bfe8bf');
if (D.agents.length) toggle('plans', `agents' plans (${D.agents.length} agents)`, '#3aa876');
const track = (t, k) => { const i = k - t.k0; return i >= 0 && i < t.p.length ? t.p[i] : null; };
function centre(polys) {
  let sx = 0, sy = 0, n = 0;
  polys.forEach(p => p.forEach(q => { sx += q[0]; sy += q[1]; n++; }));
  return [sx / n, sy / n];
}
function drawObstacles(k) {
  g.lineWidth = 1;
  D.static.forEach(o => poly(o, '#6a7fa8', '#203050', true));
  D.tracks.forEach(t => {
    const now = track(t, k), agent = agents.get(t.id);
    if (!now || !now.length) return;
    now.forEach(o => poly(o, agent ? '#3aa876' : '#6a7fa8', agent ? '#145a32' : '#203050', true));
    if (agent && shown.plans && agent.plans[k - agent.k0]) {  // an agent: its own plan, not a prediction
      g.lineWidth = 2; poly(agent.plans[k - agent.k0], null, '#1e8449', false); g.lineWidth = 1;
      return;
    }
    if (!shown.predictions) return;
    const path = [];
    for (let j = k; j <= k + D.prediction_steps; j++) { const at = track(t, j); if (!at || !at.length) break; path.push(centre(at)); }
    g.setLineDash([4, 3]); g.lineWidth = 2; poly(path, null, '#8e44ad', false); g.setLineDash([]); g.lineWidth = 1;
  });
}
function drawCandidates(k) {
  const i = Math.min(k, D.candidates.length - 1);
  const cands = D.candidates[i] || [], costs = D.costs[i] || [], reasons = D.reasons[i] || [];
  const fin = costs.filter(c => c !== null), lo = Math.min(...fin), hi = Math.max(...fin);
  const count = D.reason_names.map(() => 0);
  reasons.forEach(r => count[r || 0]++);
  g.lineWidth = 1;
  [true, false].forEach(rejected => cands.forEach((c, j) => {  // the feasible ones on top
    const r = reasons[j] || 0, v = costs[j];
    if ((r !== 0) !== rejected || !shown[r ? D.reason_names[r] : 'feasible']) return;
    poly(c, null, r ? reasonColour[r] : colour(hi > lo ? (v - lo) / (hi - lo) : 0), false);
  }));
  document.getElementById('counts').textContent = 'this cycle: ' +
    count.map((n, r) => n ? `${n} ${r ? D.reason_names[r] : 'feasible'}` : '').filter(s => s).join(', ');
}
function draw(k) {
  followBox.checked = view.follow;
  if (view.follow) { view.cx = D.ego[k][1]; view.cy = D.ego[k][2]; }
  g.clearRect(0, 0, cv.width, cv.height);
  D.lanelets.forEach(l => poly(l, '#eeeeee', '#bbbbbb', true));
  if (shown.goal) D.goal.areas.forEach(a => poly(a, '#bfe8bf', null, true));
  drawObstacles(k);
  const lightColour = {red: '#d01010', redYellow: '#f08000', yellow: '#f0d000', green: '#10a010', inactive: '#909090'};
  D.lights.forEach(l => { const q = P([l.x, l.y]); g.beginPath(); g.arc(q[0], q[1], Math.max(3, 1.2 * view.scale), 0, 2 * Math.PI);
    g.fillStyle = lightColour[l.colours[Math.min(k, l.colours.length - 1)]] || '#909090'; g.fill(); });
  drawCandidates(k);
  if (D.plans[k]) { g.lineWidth = 3; poly(D.plans[k], null, '#000', false); }
  g.setLineDash([6, 4]); g.lineWidth = 1.5; poly(D.ego.map(e => [e[1], e[2]]), null, '#d04090', false); g.setLineDash([]);
  const e = D.ego[k], c = Math.cos(e[3]), s = Math.sin(e[3]), L = D.length / 2, W = D.width / 2;
  g.lineWidth = 1;
  poly([[L, W], [-L, W], [-L, -W], [L, -W]].map(q => [e[1] + c * q[0] - s * q[1], e[2] + s * q[0] + c * q[1]]), '#f0a030', '#804000', true);
  label.textContent = `step ${k}  t = ${e[0].toFixed(1)} s  v = ${e[4].toFixed(2)} m/s  outcome: ${D.outcome}` +
    (D.hidden ? `  (${D.hidden} obstacles outside the view not drawn)` : '');
}
// The time plots: strips sharing the time axis, the slider's step as a line.
const pc = document.getElementById('plots'), h = pc.getContext('2d');
const jerk = D.ego.map((e, i) => i ? (e[5] - D.ego[i - 1][5]) / D.dt : 0);
const termColour = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22', '#17becf'];
const strips = [
  {name: 'v [m/s]', f: e => e[4], extra: D.v_des, limit: D.speed_limit, lines: [], goal: D.goal.speed},
  {name: 'a [m/s^2]', f: e => e[5], lines: [D.limits.a_min, D.limits.a_max]},
  {name: 'jerk [m/s^3]', f: (e, i) => jerk[i], lines: []},
  {name: 'a_lat [m/s^2]', f: e => e[6] * e[4] * e[4], lines: [-D.limits.a_lat_max, D.limits.a_lat_max]},
  {name: 'kappa [1/m]', f: e => e[6], lines: [-D.limits.kappa_max, D.limits.kappa_max]},
  {name: 'log10(1 + w J)', terms: D.cost_terms.map(s => s.values.map(v => v === null ? null : Math.log10(1 + Math.max(0, v)))), lines: []}];
const band = 14, sh = (pc.height - band) / strips.length, n = D.ego.length;
const tx = i => 60 + (pc.width - 70) * (n > 1 ? i / (n - 1) : 0);
function strip(st, j) {
  const top = band + j * sh, series = st.terms || [D.ego.map(st.f)];
  const vals = [].concat(...series, st.extra || [], st.limit || [], st.lines.filter(isFinite), st.goal ? [st.goal[0], st.goal[1]] : [])
    .filter(v => v !== null && isFinite(v));
  let lo = Math.min(...vals), hi = Math.max(...vals); if (!(hi - lo > 1e-9)) { lo = (isFinite(lo) ? lo : 0) - 1; hi = lo + 2; }
  const ty = v => top + sh - 6 - (sh - 12) * (v - lo) / (hi - lo);
  if (st.goal) {  // the goal's speed interval over its time window (or the whole run)
    const w = D.goal.time || [0, D.ego[n - 1][0]], i0 = Math.max(0, w[0] / D.dt), i1 = Math.min(n - 1, w[1] / D.dt);
    h.fillStyle = '#bfe8bf'; h.fillRect(tx(i0), ty(st.goal[1]), Math.max(2, tx(i1) - tx(i0)), ty(st.goal[0]) - ty(st.goal[1]));
  }
  h.strokeStyle = '#ddd'; h.strokeRect(60, top, pc.width - 70, sh - 2);
  h.fillStyle = '#333'; h.font = '11px sans-serif'; h.fillText(st.name, 2, top + 12);
  h.fillText(hi.toPrecision(3), 2, top + 24); h.fillText(lo.toPrecision(3), 2, top + sh - 6);
  const line = (ys, colour, dash) => { h.beginPath(); h.setLineDash(dash || []); h.strokeStyle = colour;
    let on = false;
    ys.forEach((y, i) => { if (y === null) { on = false; return; } on ? h.lineTo(tx(i), ty(y)) : h.moveTo(tx(i), ty(y)); on = true; });
    h.stroke(); h.setLineDash([]); };
  st.lines.forEach(l => { if (isFinite(l)) line(Array(Math.max(2, n)).fill(l), '#e33', [4, 3]); });
  if (st.extra && st.extra.length) line(st.extra, '#36c', [6, 4]);
  if (st.limit && st.limit.some(v => v !== null)) { h.lineWidth = 2; line(st.limit, '#c0392b', [2, 2]); h.lineWidth = 1; }
  h.lineWidth = 1.5;
  series.forEach((ys, m) => line(ys, st.terms ? termColour[m % termColour.length] : '#000'));
  h.lineWidth = 1;
  if (st.terms) D.cost_terms.forEach((s, m) => { h.fillStyle = termColour[m % termColour.length]; h.fillText(s.name, 150 + 75 * m, top + 12); });
}
function plots(k) {
  h.clearRect(0, 0, pc.width, pc.height);
  D.status.forEach((s, i) => { h.fillStyle = s === 'Ok' ? '#3a3' : s === 'Fallback' ? '#e90' : '#d22';
    h.fillRect(tx(i), 0, Math.max(1, tx(i + 1) - tx(i)), band - 4); });
  strips.forEach(strip);
  h.strokeStyle = '#888'; h.beginPath(); h.moveTo(tx(k), 0); h.lineTo(tx(k), pc.height); h.stroke();
}
slider.addEventListener('input', () => { draw(+slider.value); plots(+slider.value); });
cv.addEventListener('wheel', ev => {
  ev.preventDefault();
  // Zoom about the point under the mouse (about the car while following it).
  const r = cv.getBoundingClientRect(), mx = ev.clientX - r.left, my = ev.clientY - r.top;
  const wx = view.cx + (mx - cv.width / 2) / view.scale, wy = view.cy - (my - cv.height / 2) / view.scale;
  view.scale = Math.min(500, Math.max(fitScale / 4, view.scale * Math.exp(-ev.deltaY * 0.002)));
  if (!view.follow) { view.cx = wx - (mx - cv.width / 2) / view.scale; view.cy = wy + (my - cv.height / 2) / view.scale; }
  draw(+slider.value);
}, {passive: false});
let drag = null;
cv.addEventListener('mousedown', ev => { drag = [ev.clientX, ev.clientY]; });
window.addEventListener('mouseup', () => { drag = null; });
cv.addEventListener('mousemove', ev => {
  if (!drag) return;
  view.follow = false;
  view.cx -= (ev.clientX - drag[0]) / view.scale; view.cy += (ev.clientY - drag[1]) / view.scale;
  drag = [ev.clientX, ev.clientY];
  draw(+slider.value);
});
followBox.addEventListener('change', () => { view.follow = followBox.checked; draw(+slider.value); });
window.addEventListener('keydown', ev => {
  if (ev.key === 'f' || ev.key === 'F') { fit(); draw(+slider.value); }
  if (ev.key === 'c' || ev.key === 'C') { view.follow = true; draw(+slider.value); }
});
let timer = null;
document.getElementById('play').addEventListener('click', () => {
  if (timer) { clearInterval(timer); timer = null; return; }
  timer = setInterval(() => { slider.value = (+slider.value + 1) % (+slider.max + 1); draw(+slider.value); plots(+slider.value); }, 1000 * D.dt);
});
draw(0);
plots(0);
if (location.hash === '#selftest') {
  // Step the slider and click the toggles as a person would, then count pixels.
  const pixels = (ctx, c, rgb) => { const q = ctx.getImageData(0, 0, c.width, c.height).data; let m = 0;
    for (let i = 0; i < q.length; i += 4) if (rgb ? q[i] === rgb[0] && q[i + 1] === rgb[1] && q[i + 2] === rgb[2] : q[i + 3] > 0) m++;
    return m; };
  // The step with the most candidates rejected for a reason and an obstacle in view, else the middle.
  const busy = D.reasons.map((c, k) => c.filter(r => r).length * (D.tracks.some(t => track(t, k)) ? 1 : 0));
  const best = busy.indexOf(Math.max(...busy));
  slider.value = busy[best] > 0 ? Math.min(best, +slider.max) : Math.floor(slider.max / 2);
  slider.dispatchEvent(new Event('input'));
  const drawn = pixels(g, cv);
  const ego = [240, 160, 48], following = pixels(g, cv, ego);
  fit(); draw(+slider.value); const whole = pixels(g, cv, ego), goal = pixels(g, cv, [191, 232, 191]);
  view.follow = true; view.scale = Math.max(fitScale, 8) * 4; draw(+slider.value); const close = pixels(g, cv, ego);
  view.scale = Math.max(fitScale, 8); draw(+slider.value);
  // Each toggle off (clicked), then on again: the pixels the candidates and predictions change.
  const boxes = [...toggles.querySelectorAll('input')], click = keys => boxes.forEach(b => { if (keys(b.dataset.key)) b.click(); });
  const image = () => g.getImageData(0, 0, cv.width, cv.height).data;
  const changed = (a, b) => { let m = 0; for (let i = 0; i < a.length; i += 4)
    if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2] || a[i + 3] !== b[i + 3]) m++; return m; };
  const isCandidate = k => k !== 'predictions' && k !== 'goal' && k !== 'plans';
  const all = image();
  click(isCandidate); const candidates = changed(all, image()); click(isCandidate);
  click(k => k === 'predictions'); const predictions = changed(all, image()); click(k => k === 'predictions');
  const plotted = pixels(h, pc);
  document.body.setAttribute('data-selftest',
    `ok step=${slider.value} drawn=${drawn} ego=${whole}/${following}/${close} plotted=${plotted} goal=${goal} ` +
    `candidates=${candidates} predictions=${predictions} toggles=${boxes.length} errors=${errors} ` +
    `label=${label.textContent}`);
}
</script></body></html>
)HTML";
}

}  // namespace rtplan::host
