#include "viz/replay_html.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/output_text.hpp"
#include "viz/view_box.hpp"

namespace rtplan::host {
namespace {

/// Coordinates rounded to centimetres keep the page small.
nlohmann::json xy(const std::vector<Point2>& pts) {
  nlohmann::json a = nlohmann::json::array();
  for (const Point2& p : pts) a.push_back({std::round(p.x * 100) / 100, std::round(p.y * 100) / 100});
  return a;
}

const char* kPage = R"HTML(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>rtplan replay: %TITLE%</title>
<style>body{font-family:sans-serif;margin:12px}canvas{border:1px solid #999;background:#fff}#bar{margin:8px 0}</style>
</head><body>
<h3>%TITLE%</h3>
<div id="bar"><button id="play">Play</button> <input id="slider" type="range" min="0" value="0" style="width:600px">
<label><input id="follow" type="checkbox" checked> follow the car</label> <span id="label"></span></div>
<canvas id="view" width="1000" height="640"></canvas><br>
<canvas id="plots" width="1000" height="360"></canvas>
<p>Gray: lanelets; blue: obstacles; orange: ego footprint; black: chosen trajectory; green to red: feasible
candidates by cost; light gray: rejected candidates; dashed: driven path. Wheel: zoom; drag: pan;
F: the whole map; C: follow the car. Under it, over time: the cycle's status (green Ok, orange
Fallback, red Emergency or an error), speed (dashed: desired), longitudinal and lateral
acceleration and curvature, with their limits in red; the gray line is the slider's step.</p>
<script>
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
function draw(k) {
  followBox.checked = view.follow;
  if (view.follow) { view.cx = D.ego[k][1]; view.cy = D.ego[k][2]; }
  g.clearRect(0, 0, cv.width, cv.height);
  D.lanelets.forEach(l => poly(l, '#eeeeee', '#bbbbbb', true));
  D.static.forEach(o => { g.lineWidth = 1; poly(o, '#6a7fa8', '#203050', true); });
  (D.obstacles[k] || []).forEach(o => { g.lineWidth = 1; poly(o, '#6a7fa8', '#203050', true); });
  const cands = D.candidates[Math.min(k, D.candidates.length - 1)] || [], costs = D.costs[Math.min(k, D.costs.length - 1)] || [];
  const fin = costs.filter(c => c !== null), lo = Math.min(...fin), hi = Math.max(...fin);
  cands.forEach((c, i) => { g.lineWidth = 1; const v = costs[i];
    poly(c, null, v === null ? '#c8c8c8' : colour(hi > lo ? (v - lo) / (hi - lo) : 0), false); });
  if (D.plans[k]) { g.lineWidth = 3; poly(D.plans[k], null, '#000', false); }
  g.setLineDash([6, 4]); g.lineWidth = 1.5; poly(D.ego.map(e => [e[1], e[2]]), null, '#d04090', false); g.setLineDash([]);
  const e = D.ego[k], c = Math.cos(e[3]), s = Math.sin(e[3]), L = D.length / 2, W = D.width / 2;
  poly([[L, W], [-L, W], [-L, -W], [L, -W]].map(q => [e[1] + c * q[0] - s * q[1], e[2] + s * q[0] + c * q[1]]), '#f0a030', '#804000', true);
  label.textContent = `step ${k}  t = ${e[0].toFixed(1)} s  v = ${e[4].toFixed(2)} m/s  outcome: ${D.outcome}` +
    (D.hidden ? `  (${D.hidden} obstacles outside the view not drawn)` : '');
}
// The time plots: strips sharing the time axis, the slider's step as a line.
const pc = document.getElementById('plots'), h = pc.getContext('2d');
const strips = [
  {name: 'v [m/s]', f: e => e[4], extra: D.v_des, lines: []},
  {name: 'a [m/s^2]', f: e => e[5], lines: [D.limits.a_min, D.limits.a_max]},
  {name: 'a_lat [m/s^2]', f: e => e[6] * e[4] * e[4], lines: [-D.limits.a_lat_max, D.limits.a_lat_max]},
  {name: 'kappa [1/m]', f: e => e[6], lines: [-D.limits.kappa_max, D.limits.kappa_max]}];
const band = 14, sh = (pc.height - band) / strips.length, n = D.ego.length;
const tx = i => 60 + (pc.width - 70) * (n > 1 ? i / (n - 1) : 0);
function plots(k) {
  h.clearRect(0, 0, pc.width, pc.height);
  D.status.forEach((s, i) => { h.fillStyle = s === 'Ok' ? '#3a3' : s === 'Fallback' ? '#e90' : '#d22';
    h.fillRect(tx(i), 0, Math.max(1, tx(i + 1) - tx(i)), band - 4); });
  strips.forEach((st, j) => {
    const top = band + j * sh, vals = D.ego.map(st.f).concat(st.extra || []).concat(st.lines.filter(isFinite));
    let lo = Math.min(...vals), hi = Math.max(...vals); if (hi - lo < 1e-9) { lo -= 1; hi += 1; }
    const ty = v => top + sh - 6 - (sh - 12) * (v - lo) / (hi - lo);
    h.strokeStyle = '#ddd'; h.strokeRect(60, top, pc.width - 70, sh - 2);
    h.fillStyle = '#333'; h.font = '11px sans-serif'; h.fillText(st.name, 2, top + 12);
    h.fillText(hi.toPrecision(3), 2, top + 24); h.fillText(lo.toPrecision(3), 2, top + sh - 6);
    const line = (ys, colour, dash) => { h.beginPath(); h.setLineDash(dash || []); h.strokeStyle = colour;
      ys.forEach((y, i) => i ? h.lineTo(tx(i), ty(y)) : h.moveTo(tx(i), ty(y))); h.stroke(); h.setLineDash([]); };
    st.lines.forEach(l => { if (isFinite(l)) line([l, l].concat(Array(Math.max(0, n - 2)).fill(l)), '#e33', [4, 3]); });
    if (st.extra && st.extra.length) line(st.extra, '#36c', [6, 4]);
    h.lineWidth = 1.5; line(D.ego.map(st.f), '#000'); h.lineWidth = 1;
  });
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
  timer = setInterval(() => { slider.value = (+slider.value + 1) % (+slider.max + 1); draw(+slider.value); }, 1000 * D.dt);
});
draw(0);
plots(0);
if (location.hash === '#selftest') {
  // Step the slider as a person would, then count the pixels that are not background.
  slider.value = Math.floor(slider.max / 2);
  slider.dispatchEvent(new Event('input'));
  const px = g.getImageData(0, 0, cv.width, cv.height).data;
  let drawn = 0;
  for (let i = 0; i < px.length; i += 4) if (px[i + 3] > 0) drawn++;
  // The car's own colour at three zooms: the whole map, following (the default), 4x closer.
  const egoPixels = () => { const q = g.getImageData(0, 0, cv.width, cv.height).data; let n = 0;
    for (let i = 0; i < q.length; i += 4) if (q[i] === 240 && q[i + 1] === 160 && q[i + 2] === 48) n++; return n; };
  const following = egoPixels();
  fit(); draw(+slider.value); const whole = egoPixels();
  view.follow = true; view.scale = Math.max(fitScale, 8) * 4; draw(+slider.value); const close = egoPixels();
  view.scale = Math.max(fitScale, 8); draw(+slider.value);
  const pp = h.getImageData(0, 0, pc.width, pc.height).data;
  let plotted = 0;
  for (let i = 0; i < pp.length; i += 4) if (pp[i + 3] > 0) plotted++;
  document.body.setAttribute('data-selftest',
    `ok step=${slider.value} drawn=${drawn} ego=${whole}/${following}/${close} plotted=${plotted} label=${label.textContent}`);
}
</script></body></html>
)HTML";

/// The obstacles the page draws: those that never move once ("static"), the others per
/// step ("obstacles"), and none outside the view (ViewBox); "hidden" counts the obstacles
/// never drawn.
void add_obstacles(nlohmann::json& d, const ReplayRun& r, const commonroad::Scenario& sc) {
  std::vector<Point2> path;
  for (const ReplayPose& e : r.ego) path.push_back({e.x, e.y});
  const ViewBox view = scene_view(sc, path);
  const int step0 = r.first_step;
  d["static"] = nlohmann::json::array();
  std::vector<const commonroad::Obstacle*> moving;
  std::size_t hidden = 0;
  for (const commonroad::Obstacle& o : sc.obstacles) {
    if (o.dynamic || !o.trajectory.empty() || !o.occupancies.empty()) {
      moving.push_back(&o);
      continue;
    }
    bool seen = false;
    for (const auto& p : commonroad::place_shapes(o.shapes, o.initial.x, o.initial.y, o.initial.theta))
      if (view.sees(p)) d["static"].push_back(xy(p)), seen = true;
    hidden += seen ? 0 : 1;
  }
  std::vector<bool> seen(moving.size(), false);
  d["obstacles"] = nlohmann::json::array();
  for (std::size_t k = 0; k < r.ego.size(); ++k) {
    nlohmann::json at = nlohmann::json::array();
    for (std::size_t i = 0; i < moving.size(); ++i)
      for (const auto& p : moving[i]->occupied_at(step0 + static_cast<int>(k)))
        if (view.sees(p)) at.push_back(xy(p)), seen[i] = true;
    d["obstacles"].push_back(at);
  }
  for (const bool b : seen) hidden += b ? 0 : 1;
  d["hidden"] = hidden;
}

}  // namespace

std::string replay_html(const ReplayRun& r, const commonroad::Scenario& sc) {
  nlohmann::json d;
  d["dt"] = r.dt;
  d["outcome"] = r.outcome;
  d["length"] = r.length;
  d["width"] = r.width;
  d["lanelets"] = nlohmann::json::array();
  for (const auto& [id, l] : sc.lanelets) d["lanelets"].push_back(xy(l.polygon()));
  d["ego"] = nlohmann::json::array();
  for (const ReplayPose& e : r.ego) d["ego"].push_back({e.t, e.x, e.y, e.theta, e.v, e.a, e.kappa});
  d["v_des"] = r.v_des;
  d["status"] = r.status;
  d["limits"] = {{"a_min", r.limits.a_min}, {"a_max", r.limits.a_max}, {"a_lat_max", r.limits.a_lat_max},
                 {"kappa_max", r.limits.kappa_max}};
  add_obstacles(d, r, sc);
  d["plans"] = nlohmann::json::array();
  for (const auto& p : r.plans) d["plans"].push_back(xy(p));
  d["candidates"] = nlohmann::json::array();
  d["costs"] = nlohmann::json::array();
  for (std::size_t k = 0; k < r.candidates.size(); ++k) {
    nlohmann::json cs = nlohmann::json::array(), costs = nlohmann::json::array();
    for (std::size_t i = 0; i < r.candidates[k].size(); ++i) {
      cs.push_back(xy(r.candidates[k][i]));
      const double c = r.costs[k][i];
      costs.push_back(std::isfinite(c) ? nlohmann::json(std::log1p(c)) : nlohmann::json(nullptr));
    }
    d["candidates"].push_back(cs);
    d["costs"].push_back(costs);
  }
  std::string page = kPage;
  const std::string safe_title = xml_escape(r.title);
  for (std::size_t p = page.find("%TITLE%"); p != std::string::npos; p = page.find("%TITLE%", p + safe_title.size()))
    page.replace(p, 7, safe_title);
  page.replace(page.find("%DATA%"), 6, script_safe_json(d.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
  return page;
}

}  // namespace rtplan::host
