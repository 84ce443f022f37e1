#include "viz/candidates_plot.hpp"

#include <limits>
#include <algorithm>
#include <cmath>

#include "viz/svg_plot.hpp"

namespace rtplan::host {
namespace {

/// The world polygon of obstacle `o` at pose p.
void obstacle_outline(const Obstacle& o, const Pose& p, std::vector<double>& x, std::vector<double>& y) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  auto add = [&](double lx, double ly) {
    x.push_back(p.x + c * lx - s * ly);
    y.push_back(p.y + s * lx + c * ly);
  };
  if (o.shape.type == ShapeType::Rectangle) {
    const double l = 0.5 * o.shape.length, w = 0.5 * o.shape.width;
    add(l, w), add(-l, w), add(-l, -w), add(l, -w);
  } else if (o.shape.type == ShapeType::Circle) {
    for (int k = 0; k < 16; ++k) add(o.shape.radius * std::cos(k * M_PI / 8), o.shape.radius * std::sin(k * M_PI / 8));
  } else {
    for (const Point2& v : o.shape.vertices) add(v.x, v.y);
  }
}

/// The region of the figure: the candidates' bounding box with a margin [m].
struct Region {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -std::numeric_limits<double>::infinity(), y0 = std::numeric_limits<double>::infinity(), y1 = -std::numeric_limits<double>::infinity();
  void add(double x, double y) {
    x0 = std::min(x0, x); x1 = std::max(x1, x); y0 = std::min(y0, y); y1 = std::max(y1, y);
  }
  [[nodiscard]] bool contains(double x, double y, double margin) const {
    return x >= x0 - margin && x <= x1 + margin && y >= y0 - margin && y <= y1 + margin;
  }
};

/// Obstacles and road boundaries near the candidates (Cartesian figure only).
void draw_scene(SvgPlot& plot, const Region& region, std::span<const Obstacle> obstacles,
                std::span<const Point2> left, std::span<const Point2> right, double s_count) {
  for (std::span<const Point2> b : {left, right}) {
    SvgLine l;
    for (const Point2& p : b) {
      if (!region.contains(p.x, p.y, 8.0)) continue;
      l.x.push_back(p.x);
      l.y.push_back(p.y);
    }
    l.color = "#555";
    l.width = 1.5;
    if (!b.empty()) plot.add_line(l);
  }
  for (const Obstacle& o : obstacles) {
    std::vector<double> x, y;
    const Pose now = o.prediction.empty() ? o.current : o.prediction[0];
    if (!region.contains(now.x, now.y, 15.0)) continue;
    obstacle_outline(o, now, x, y);
    plot.add_polygon(x, y, "#6a7fa8", "#203050");
    x.clear();
    y.clear();
    Pose end = now;
    if (!o.prediction.empty()) {
      end = o.prediction.back();
    } else {
      end.x += o.speed * s_count * std::cos(now.theta);
      end.y += o.speed * s_count * std::sin(now.theta);
    }
    obstacle_outline(o, end, x, y);
    plot.add_polygon(x, y, "none", "#6a7fa8");
  }
}

/// Builds the figure; `cartesian` selects (x, y) over (s, d).
std::string render(const Planner& planner, const PlannerOutput& out, bool cartesian,
                   std::span<const Obstacle> obstacles = {}, std::span<const Point2> left = {},
                   std::span<const Point2> right = {}) {
  SvgPlot plot(cartesian ? "Candidates (Cartesian)" : "Candidates (curvilinear)",
               cartesian ? "x [m]" : "s [m]", cartesian ? "y [m]" : "d [m]", cartesian);
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  for (const Candidate& c : out.candidates)
    if (c.reason == RejectReason::None) {
      lo = std::min(lo, std::log(1.0 + c.cost.total));
      hi = std::max(hi, std::log(1.0 + c.cost.total));
    }
  if (cartesian) {
    // The reference path around the candidates (20 m before and after them).
    double s_lo = std::numeric_limits<double>::infinity(), s_hi = -std::numeric_limits<double>::infinity();
    for (const TrajectoryPoint& p : out.trajectory) {
      s_lo = std::min(s_lo, p.s);
      s_hi = std::max(s_hi, p.s);
    }
    for (std::size_t i = 0; i < out.candidates.size(); ++i) {
      Trajectory t;
      planner.candidate_trajectory(i, t);
      if (!t.empty()) s_hi = std::max(s_hi, t.back().s);
    }
    SvgLine ref;
    const ReferencePath& path = planner.reference_path();
    for (std::size_t k = 0; k < path.size(); ++k) {
      const double s = static_cast<double>(k) * path.ds();
      if (s < s_lo - 20.0 || s > s_hi + 20.0) continue;
      ref.x.push_back(path.sample(k).x);
      ref.y.push_back(path.sample(k).y);
    }
    ref.color = "#4060c0";
    ref.dashed = true;
    plot.add_line(ref);
  }
  auto line_of = [&](const Trajectory& t) {
    SvgLine l;
    for (const TrajectoryPoint& p : t) {
      l.x.push_back(cartesian ? p.x : p.s);
      l.y.push_back(cartesian ? p.y : p.d);
    }
    return l;
  };
  // Infeasible first, so that feasible candidates are drawn on top of them.
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < out.candidates.size(); ++i) {
      const Candidate& c = out.candidates[i];
      if ((c.reason == RejectReason::None) != (pass == 1)) continue;
      Trajectory t;
      planner.candidate_trajectory(i, t);
      SvgLine l = line_of(t);
      const double u = hi > lo ? (std::log(1.0 + c.cost.total) - lo) / (hi - lo) : 0.0;
      l.color = pass == 0 ? "#b0b0b0" : green_to_red(u);
      plot.add_line(l);
    }
  if (cartesian) {
    Region region;
    for (std::size_t i = 0; i < out.candidates.size(); ++i) {
      Trajectory t;
      planner.candidate_trajectory(i, t);
      for (const TrajectoryPoint& p : t) region.add(p.x, p.y);
    }
    for (const TrajectoryPoint& p : out.trajectory) region.add(p.x, p.y);
    const double horizon = planner.config().horizon.dt * planner.config().horizon.steps;
    draw_scene(plot, region, obstacles, left, right, horizon);
  }
  SvgLine best = line_of(out.trajectory);
  best.width = 3.0;
  plot.add_line(best);
  plot.add_legend("infeasible", "#b0b0b0", 1);
  plot.add_legend("feasible, low cost", green_to_red(0), 1);
  plot.add_legend("feasible, high cost", green_to_red(1), 1);
  plot.add_legend(out.status == PlanStatus::Ok || out.status == PlanStatus::BudgetExhausted ? "optimum" : "fallback", "#000", 3);
  if (cartesian) plot.add_legend("reference path", "#4060c0", 1);
  if (cartesian && (!left.empty() || !right.empty())) plot.add_legend("road boundary", "#555", 1.5);
  if (cartesian && !obstacles.empty()) plot.add_legend("obstacle (now / end)", "#6a7fa8", 4);
  return plot.render();
}

}  // namespace

std::string candidates_sd_svg(const Planner& planner, const PlannerOutput& output) {
  return render(planner, output, false);
}

std::string candidates_xy_svg(const Planner& planner, const PlannerOutput& output, std::span<const Obstacle> obstacles,
                              std::span<const Point2> left, std::span<const Point2> right) {
  return render(planner, output, true, obstacles, left, right);
}

}  // namespace rtplan::host
