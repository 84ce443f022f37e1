#include "viz/replay_html.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "io/output_text.hpp"
#include "viz/replay_page.hpp"
#include "viz/view_box.hpp"

namespace rtplan::host {
namespace {

/// Coordinates rounded to centimetres keep the page small.
nlohmann::json xy(const std::vector<Point2>& pts) {
  nlohmann::json a = nlohmann::json::array();
  for (const Point2& p : pts) a.push_back({std::round(p.x * 100) / 100, std::round(p.y * 100) / 100});
  return a;
}


/// The obstacles the page draws: those that never move once ("static"), the others as
/// tracks (their polygons per ego step from their first step in view, "k0"; the page
/// draws each step's and the path ahead as the prediction), and none never in the view
/// (ViewBox); "hidden" counts the obstacles never drawn.
void add_obstacles(nlohmann::json& d, const ReplayRun& r, const commonroad::Scenario& sc) {
  std::vector<Point2> path;
  for (const ReplayPose& e : r.ego) path.push_back({e.x, e.y});
  const ViewBox view = scene_view(sc, path);
  d["static"] = nlohmann::json::array();
  d["tracks"] = nlohmann::json::array();
  std::size_t hidden = 0;
  for (const commonroad::Obstacle& o : sc.obstacles) {
    bool seen = false;
    if (!o.dynamic && o.trajectory.empty() && o.occupancies.empty()) {
      for (const auto& p : commonroad::place_shapes(o.shapes, o.initial.x, o.initial.y, o.initial.theta))
        if (view.sees(p)) d["static"].push_back(xy(p)), seen = true;
      hidden += seen ? 0 : 1;
      continue;
    }
    nlohmann::json steps = nlohmann::json::array();
    std::size_t k0 = 0, last = 0;  // the first and one past the last step with a polygon
    for (std::size_t k = 0; k < r.ego.size(); ++k) {
      nlohmann::json at = nlohmann::json::array();
      for (const auto& p : o.occupied_at(r.first_step + static_cast<int>(k))) {
        seen = seen || view.sees(p);
        at.push_back(xy(p));
      }
      if (at.empty() && steps.empty()) continue;
      if (steps.empty()) k0 = k;
      steps.push_back(std::move(at));
      if (!steps.back().empty()) last = steps.size();
    }
    if (!seen) {
      ++hidden;
      continue;
    }
    steps.erase(steps.begin() + static_cast<std::ptrdiff_t>(last), steps.end());
    d["tracks"].push_back({{"id", o.id}, {"k0", k0}, {"p", std::move(steps)}});
  }
  d["hidden"] = hidden;
}

/// The goal: its areas, speed interval and time window ([lo, hi] or null).
nlohmann::json goal_json(const ReplayGoal& g) {
  nlohmann::json areas = nlohmann::json::array();
  for (const auto& a : g.areas) areas.push_back(xy(a));
  auto interval = [](const std::optional<ReplayInterval>& i) { return i ? nlohmann::json{i->lo, i->hi} : nlohmann::json(nullptr); };
  return {{"areas", areas}, {"speed", interval(g.speed)}, {"time", interval(g.time)}};
}

/// Each candidate's polyline, its cost (log1p; null: rejected) and its reason, per cycle.
void add_candidates(nlohmann::json& d, const ReplayRun& r) {
  d["candidates"] = nlohmann::json::array();
  d["costs"] = nlohmann::json::array();
  d["reasons"] = nlohmann::json::array();
  for (std::size_t k = 0; k < r.candidates.size(); ++k) {
    nlohmann::json cs = nlohmann::json::array(), costs = nlohmann::json::array(), reasons = nlohmann::json::array();
    for (std::size_t i = 0; i < r.candidates[k].size(); ++i) {
      cs.push_back(xy(r.candidates[k][i]));
      const double c = k < r.costs.size() && i < r.costs[k].size() ? r.costs[k][i] : std::numeric_limits<double>::infinity();
      costs.push_back(std::isfinite(c) ? nlohmann::json(std::log1p(c)) : nlohmann::json(nullptr));
      reasons.push_back(k < r.reasons.size() && i < r.reasons[k].size() ? r.reasons[k][i] : 0);
    }
    d["candidates"].push_back(std::move(cs));
    d["costs"].push_back(std::move(costs));
    d["reasons"].push_back(std::move(reasons));
  }
  d["reason_names"] = r.reason_names.empty() ? nlohmann::json::array({"None"}) : nlohmann::json(r.reason_names);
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
  d["speed_limit"] = nlohmann::json::array();
  for (const std::optional<double>& v : r.speed_limit) d["speed_limit"].push_back(v ? nlohmann::json(*v) : nlohmann::json(nullptr));
  d["lights"] = nlohmann::json::array();
  for (const ReplayLight& l : r.lights) d["lights"].push_back({{"x", l.x}, {"y", l.y}, {"colours", l.colours}});
  d["status"] = r.status;
  d["limits"] = {{"a_min", r.limits.a_min}, {"a_max", r.limits.a_max}, {"a_lat_max", r.limits.a_lat_max},
                 {"kappa_max", r.limits.kappa_max}};
  add_obstacles(d, r, sc);
  d["plans"] = nlohmann::json::array();
  for (const auto& p : r.plans) d["plans"].push_back(xy(p));
  add_candidates(d, r);
  d["cost_terms"] = nlohmann::json::array();
  for (const ReplaySeries& s : r.cost_terms) {
    nlohmann::json v = nlohmann::json::array();
    for (const auto& x : s.values) v.push_back(x && std::isfinite(*x) ? nlohmann::json(*x) : nlohmann::json(nullptr));
    d["cost_terms"].push_back({{"name", s.name}, {"values", std::move(v)}});
  }
  d["goal"] = goal_json(r.goal);
  d["prediction_steps"] = r.prediction_steps;
  d["agents"] = nlohmann::json::array();
  for (const ReplayAgent& a : r.agents) {
    nlohmann::json plans = nlohmann::json::array();
    for (const auto& p : a.plans) plans.push_back(xy(p));
    d["agents"].push_back({{"id", a.id}, {"k0", a.k0}, {"plans", std::move(plans)}});
  }
  std::string page = replay_page_template();
  const std::string safe_title = xml_escape(r.title);
  for (std::size_t p = page.find("%TITLE%"); p != std::string::npos; p = page.find("%TITLE%", p + safe_title.size()))
    page.replace(p, 7, safe_title);
  page.replace(page.find("%DATA%"), 6, script_safe_json(d.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
  return page;
}

}  // namespace rtplan::host
