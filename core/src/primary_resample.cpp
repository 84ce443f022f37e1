#include "rtplan/primary_resample.hpp"

#include <cmath>

#include "rtplan/capacity.hpp"
#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

bool finite_point(const TrajectoryPoint& p) {
  return std::isfinite(p.t) && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta) &&
         std::isfinite(p.v) && std::isfinite(p.a) && std::isfinite(p.kappa) && std::isfinite(p.s) && std::isfinite(p.d);
}

VerifyResult rejected(VerifyCheck c, std::size_t index) { return {c, static_cast<std::int32_t>(index), -1}; }

}  // namespace

TrajectoryPoint interpolate(const TrajectoryPoint& a, const TrajectoryPoint& b, double t) {
  const double f = t <= a.t ? 0.0 : (t - a.t) / (b.t - a.t);
  TrajectoryPoint p;
  p.t = t;
  p.x = a.x + f * (b.x - a.x);
  p.y = a.y + f * (b.y - a.y);
  p.theta = pm::wrap_angle(a.theta + f * pm::wrap_angle(b.theta - a.theta));
  p.v = a.v + f * (b.v - a.v);
  p.a = a.a + f * (b.a - a.a);
  p.kappa = a.kappa + f * (b.kappa - a.kappa);
  p.s = a.s + f * (b.s - a.s);
  p.d = a.d + f * (b.d - a.d);
  return p;
}

VerifyResult resample_primary(std::span<const TrajectoryPoint> points, double age, double dt, std::size_t steps,
                              double time_start, Trajectory& out) {
  out.clear();
  // 1. What cannot be checked: too few or too many points, not finite, time not increasing.
  if (points.size() < 2 || points.size() > kMaxPrimaryPoints) return rejected(VerifyCheck::Shape, points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!finite_point(points[i])) return rejected(VerifyCheck::NotFinite, i);
    if (i > 0 && !(points[i].t > points[i - 1].t)) return rejected(VerifyCheck::Time, i);
  }
  if (points[0].t > age + time_start) return rejected(VerifyCheck::Time, 0);
  // 2. The grid from `age` on, up to the primary's end or the horizon; the segment index
  // only moves forward (both time sequences increase).
  const std::size_t last = steps < kMaxPoints - 1 ? steps : kMaxPoints - 1;
  std::size_t seg = 0;
  for (std::size_t k = 0; k <= last; ++k) {
    const double t = age + static_cast<double>(k) * dt;
    if (t > points[points.size() - 1].t) break;
    while (seg + 2 < points.size() && points[seg + 1].t < t) ++seg;
    TrajectoryPoint p = interpolate(points[seg], points[seg + 1], t);
    p.t = static_cast<double>(k) * dt;
    out.push_back(p);
  }
  if (out.size() < 2) {
    out.clear();
    return rejected(VerifyCheck::Shape, points.size() - 1);
  }
  return {};
}

}  // namespace rtplan
