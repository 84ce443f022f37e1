#include "sim/plan_sample.hpp"

#include <cmath>
#include <numbers>

namespace rtplan::sim {

TrajectoryPoint plan_at(const Trajectory& plan, double t) {
  if (t <= plan[0].t) return plan[0];
  std::size_t j = 1;
  while (j < plan.size() && plan[j].t < t) ++j;
  if (j == plan.size()) return plan[plan.size() - 1];
  const TrajectoryPoint& a = plan[j - 1];
  const TrajectoryPoint& b = plan[j];
  if (t == b.t) return b;
  const double h = b.t - a.t;
  const double u = (t - a.t) / h;
  const auto lerp = [u](double p, double q) { return p + u * (q - p); };
  // Hermite basis; the tangents are the velocities times the interval (d/du = h d/dt).
  const double h00 = (1.0 + 2.0 * u) * (1.0 - u) * (1.0 - u), h10 = u * (1.0 - u) * (1.0 - u);
  const double h01 = u * u * (3.0 - 2.0 * u), h11 = u * u * (u - 1.0);
  const double ax = a.v * std::cos(a.theta) * h, ay = a.v * std::sin(a.theta) * h;
  const double bx = b.v * std::cos(b.theta) * h, by = b.v * std::sin(b.theta) * h;
  TrajectoryPoint p;
  p.t = t;
  p.x = h00 * a.x + h10 * ax + h01 * b.x + h11 * bx;
  p.y = h00 * a.y + h10 * ay + h01 * b.y + h11 * by;
  double turn = b.theta - a.theta;
  if (turn > std::numbers::pi) turn -= 2.0 * std::numbers::pi;
  if (turn < -std::numbers::pi) turn += 2.0 * std::numbers::pi;
  p.theta = std::remainder(a.theta + u * turn, 2.0 * std::numbers::pi);
  p.v = lerp(a.v, b.v);
  p.a = lerp(a.a, b.a);
  p.kappa = lerp(a.kappa, b.kappa);
  p.s = lerp(a.s, b.s);
  p.d = lerp(a.d, b.d);
  return p;
}

double planning_step(double scenario_dt, double configured_dt) { return scenario_dt < configured_dt ? configured_dt : scenario_dt; }

}  // namespace rtplan::sim
