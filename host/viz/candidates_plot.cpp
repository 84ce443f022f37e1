#include "viz/candidates_plot.hpp"

#include <algorithm>
#include <cmath>

#include "viz/svg_plot.hpp"

namespace rtplan::host {
namespace {

/// Builds the figure; `cartesian` selects (x, y) over (s, d).
std::string render(const Planner& planner, const PlannerOutput& out, bool cartesian) {
  SvgPlot plot(cartesian ? "Candidates (Cartesian)" : "Candidates (curvilinear)",
               cartesian ? "x [m]" : "s [m]", cartesian ? "y [m]" : "d [m]", cartesian);
  double lo = INFINITY, hi = -INFINITY;
  for (const Candidate& c : out.candidates)
    if (c.reason == RejectReason::None) {
      lo = std::min(lo, std::log(1.0 + c.cost.total));
      hi = std::max(hi, std::log(1.0 + c.cost.total));
    }
  if (cartesian) {
    // The reference path around the candidates (20 m before and after them).
    double s_lo = INFINITY, s_hi = -INFINITY;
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
  SvgLine best = line_of(out.trajectory);
  best.width = 3.0;
  plot.add_line(best);
  plot.add_legend("infeasible", "#b0b0b0", 1);
  plot.add_legend("feasible, low cost", green_to_red(0), 1);
  plot.add_legend("feasible, high cost", green_to_red(1), 1);
  plot.add_legend(out.status == PlanStatus::Ok ? "optimum" : "fallback", "#000", 3);
  if (cartesian) plot.add_legend("reference path", "#4060c0", 1);
  return plot.render();
}

}  // namespace

std::string candidates_sd_svg(const Planner& planner, const PlannerOutput& output) {
  return render(planner, output, false);
}

std::string candidates_xy_svg(const Planner& planner, const PlannerOutput& output) {
  return render(planner, output, true);
}

}  // namespace rtplan::host
