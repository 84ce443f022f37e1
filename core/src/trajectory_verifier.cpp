// Planner::verify: rtplan's checks on an external trajectory (see trajectory_verifier.hpp).
#include <cmath>

#include "rtplan/geometry.hpp"
#include "rtplan/planner.hpp"
#include "rtplan/portable_math.hpp"
#include "rtplan/traffic_rules.hpp"

namespace rtplan {
namespace {

VerifyResult failed(VerifyCheck c, std::int32_t index, std::int32_t obstacle = -1) { return {c, index, obstacle}; }

bool finite(const TrajectoryPoint& p) {
  return std::isfinite(p.t) && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta) && std::isfinite(p.v) &&
         std::isfinite(p.a) && std::isfinite(p.kappa);
}

/// Well-formed: size, finite fields, time from 0 and increasing.
VerifyResult check_shape(const Trajectory& t, const VerifyTolerances& tol) {
  if (t.size() < 2) return failed(VerifyCheck::Shape, -1);
  for (std::size_t i = 0; i < t.size(); ++i)
    if (!finite(t[i])) return failed(VerifyCheck::NotFinite, static_cast<std::int32_t>(i));
  if (std::fabs(t[0].t) > tol.time_start) return failed(VerifyCheck::Time, 0);
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i].t > t[i - 1].t)) return failed(VerifyCheck::Time, static_cast<std::int32_t>(i));
  return {};
}

/// The planner's limits at points 1..n-1, the rates between consecutive points.
VerifyResult check_kinematics(const Trajectory& t, const FeasibilityLimits& lim, const VehicleParams& vp,
                              const VerifyTolerances& tol) {
  const double margin = tol.margin;
  const double m = 1.0 + margin;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const TrajectoryPoint& p = t[i];
    const TrajectoryPoint& q = t[i - 1];
    const auto idx = static_cast<std::int32_t>(i);
    const double dt = p.t - q.t;
    if (p.v < -margin || p.v > lim.v_max * m) return failed(VerifyCheck::Velocity, idx);
    if (p.a < lim.a_min * m || p.a > lim.a_max * m || (p.v > lim.v_switch && p.a * p.v > lim.power_limit * m))
      return failed(VerifyCheck::Acceleration, idx);
    const double a_lat = p.kappa * p.v * p.v;
    if (std::fabs(p.kappa) > lim.kappa_max * m || std::fabs(a_lat) > lim.a_lat_max * m)
      return failed(VerifyCheck::Curvature, idx);
    // The friction circle at the point.
    if (p.a * p.a + a_lat * a_lat > lim.friction_sq * m * m) return failed(VerifyCheck::Friction, idx);
    if (std::fabs(p.kappa - q.kappa) > vp.kappa_dot_max * dt * m + margin * lim.kappa_max)
      return failed(VerifyCheck::CurvatureRate, idx);
    const double v_mean = 0.5 * (std::fabs(p.v) + std::fabs(q.v));
    if (std::fabs(pm::wrap_angle(p.theta - q.theta)) > lim.kappa_max * v_mean * dt * m + margin)
      return failed(VerifyCheck::YawRate, idx);
    // ... and as the step between the two states needs it.
    if (step_acceleration(q, p) > lim.friction_max * (1.0 + tol.friction)) return failed(VerifyCheck::Friction, idx);
  }
  return {};
}

/// Positions that the speeds explain: each point may be feasible on its own while the car
/// jumps between them.
VerifyResult check_motion(const Trajectory& t, const VerifyTolerances& tol) {
  for (std::size_t i = 1; i < t.size(); ++i)
    if (motion_excess(t[i - 1], t[i], tol) > 0.0) return failed(VerifyCheck::Motion, static_cast<std::int32_t>(i));
  return {};
}

/// Pose of `o` at time `t` (linear between its prediction steps of `dt`; constant velocity
/// without a prediction); false when it does not exist then.
bool obstacle_pose(const Obstacle& o, double t, double dt, Pose& out) {
  const double u = t / dt;
  const auto step = static_cast<std::size_t>(u + 0.5);
  if (step < o.first_step || step > o.last_step) return false;
  if (o.prediction.empty()) {
    out = {o.current.x + o.speed * t * pm::cos(o.current.theta), o.current.y + o.speed * t * pm::sin(o.current.theta),
           o.current.theta};
    return true;
  }
  const std::size_t n = o.prediction.size();
  const auto k = static_cast<std::size_t>(u);
  if (k + 1 >= n) {
    out = o.prediction[n - 1];
    return true;
  }
  const Pose& a = o.prediction[k];
  const Pose& b = o.prediction[k + 1];
  const double f = u - static_cast<double>(k);
  out = {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.theta + f * pm::wrap_angle(b.theta - a.theta)};
  return true;
}

/// Radius of a circle around the shape's reference point that contains it [m].
double bounding_radius(const ObstacleShape& s) {
  if (s.type == ShapeType::Circle) return s.radius;
  if (s.type == ShapeType::Rectangle) return 0.5 * std::sqrt(s.length * s.length + s.width * s.width);
  double r2 = 0.0;
  for (const Point2& v : s.vertices) r2 = std::fmax(r2, v.x * v.x + v.y * v.y);
  return std::sqrt(r2);
}

/// True if the shape of `o` at pose `p` meets the polygon `ego` (4 corners) around
/// `centre` within `ego_radius` (a bounding-circle test first: most pairs are far apart).
bool shape_meets(const ObstacleShape& s, const Pose& p, const Point2 ego[4], Point2 centre, double ego_radius) {
  const double dx = p.x - centre.x, dy = p.y - centre.y, reach = ego_radius + bounding_radius(s);
  if (dx * dx + dy * dy > reach * reach) return false;
  const double c = pm::cos(p.theta), sn = pm::sin(p.theta);
  if (s.type == ShapeType::Circle) return capsule_intersects_polygon({p.x, p.y}, {p.x, p.y}, s.radius, ego, 4);
  Point2 poly[kMaxPolygonVertices > 4 ? kMaxPolygonVertices : 4];
  std::size_t n = 4;
  if (s.type == ShapeType::Rectangle) {
    box_corners({p.x, p.y, c, sn, 0.5 * s.length, 0.5 * s.width}, poly);
  } else {
    n = s.vertices.size();
    for (std::size_t i = 0; i < n; ++i)
      poly[i] = {p.x + c * s.vertices[i].x - sn * s.vertices[i].y, p.y + sn * s.vertices[i].x + c * s.vertices[i].y};
  }
  return polygons_intersect(poly, n, ego, 4);
}

/// The cycle's traffic rules along the path, as plan() holds its own candidates to them:
/// points projected onto the reference path (speed taken along it: the stop-line check
/// is then on the safe side), a start above the limit coming down at limit_decel, lines the
/// start cannot stop before waived. Points the path does not cover are not subject to them.
VerifyResult check_rules(const Trajectory& t, const TrafficRules& rules, const ReferencePath& path, double half_length,
                         const RulesConfig& config) {
  if (rules.speed_limits.empty() && rules.stop_lines.empty()) return {};
  double s[kMaxPoints], d[kMaxPoints], v[kMaxPoints], time[kMaxPoints];
  std::size_t n = 0;
  for (; n < t.size(); ++n) {
    Projection pr;
    if (path.project(t[n].x, t[n].y, pr) != PlanStatus::Ok) break;
    s[n] = pr.s, d[n] = pr.d, v[n] = std::fabs(t[n].v), time[n] = t[n].t;
  }
  if (n < 2) return {};
  const Feasibility speed = check_speed_limits(s, d, v, time, n, rules, config.limit_decel);
  if (speed.reason != RejectReason::None) return failed(VerifyCheck::SpeedLimit, static_cast<std::int32_t>(speed.step));
  const std::uint32_t waived = unstoppable_lines(rules, s[0] + half_length, v[0], config.stop_decel_max);
  const Feasibility line = check_stop_lines(s, v, time, n, half_length, rules, config.stop_decel_max, waived);
  if (line.reason != RejectReason::None) return failed(VerifyCheck::StopLine, static_cast<std::int32_t>(line.step));
  return {};
}

}  // namespace

double motion_excess(const TrajectoryPoint& a, const TrajectoryPoint& b, const VerifyTolerances& tol) {
  const double travel = 0.5 * (std::fabs(a.v) + std::fabs(b.v)) * (b.t - a.t), dx = b.x - a.x, dy = b.y - a.y;
  return std::fabs(std::sqrt(dx * dx + dy * dy) - travel) - (tol.motion + tol.margin * travel);
}

double step_acceleration(const TrajectoryPoint& a, const TrajectoryPoint& b) {
  const double dt = b.t - a.t;
  if (!(dt > 0.0)) return 0.0;
  const double a_lon = (b.v - a.v) / dt;
  const double a_lat = 0.5 * (a.v + b.v) * pm::wrap_angle(b.theta - a.theta) / dt;
  return std::sqrt(a_lon * a_lon + a_lat * a_lat);
}

VerifyResult Planner::verify(const Trajectory& t, const PlannerInput& now, double age, const VerifyTolerances& tol) const {
  // 1. Well-formed, 2. fresh, 3. starts at the ego state.
  if (const VerifyResult r = check_shape(t, tol); !r.ok()) return r;
  if (!(age <= tol.max_age)) return failed(VerifyCheck::Stale, -1);
  const EgoState& e = now.ego;
  const double dx = t[0].x - e.x, dy = t[0].y - e.y;
  if (dx * dx + dy * dy > tol.position * tol.position || std::fabs(pm::wrap_angle(t[0].theta - e.theta)) > tol.heading ||
      std::fabs(t[0].v - e.v) > tol.speed)
    return failed(VerifyCheck::Start, 0);
  // 4. The planner's kinematic limits.
  if (const VerifyResult r = check_kinematics(t, limits_, config_.vehicle, tol); !r.ok()) return r;
  // 5. Collision with the predicted obstacles, 6. the road, at every point.
  const double ego_radius = std::sqrt(footprint_.half_length * footprint_.half_length + footprint_.half_width * footprint_.half_width);
  // As in planning: a start already beyond the road allows that much, no more.
  double road_allowance = footprint_.road_tolerance;
  for (std::size_t i = 0; i < t.size(); ++i) {
    Point2 ego[4];
    const double c = pm::cos(t[i].theta), sn = pm::sin(t[i].theta);
    box_corners({t[i].x, t[i].y, c, sn, footprint_.half_length, footprint_.half_width}, ego);
    for (std::size_t k = 0; k < now.obstacles.size(); ++k) {
      Pose p;
      if (obstacle_pose(now.obstacles[k], t[i].t, config_.horizon.dt, p) && shape_meets(now.obstacles[k].shape, p, ego, {t[i].x, t[i].y}, ego_radius))
        return failed(VerifyCheck::Collision, static_cast<std::int32_t>(i), static_cast<std::int32_t>(k));
    }
    if (!road_.enabled()) continue;
    Projection pr;
    const bool projected = path_.project(t[i].x, t[i].y, pr) == PlanStatus::Ok;
    const double s_hint = projected ? pr.s : -1.0;
    if (i == 0) road_allowance = road_.start_allowance(path_, ego, 4, s_hint, road_allowance);
    // The quick check in the path's frame first (the heading relative to the path's), the
    // corner projections only where it cannot tell: the same verdicts, far fewer projections.
    const FootprintInFrame box{footprint_.half_length, footprint_.half_width, sn * pr.ref.cos_theta - c * pr.ref.sin_theta,
                               c * pr.ref.cos_theta + sn * pr.ref.sin_theta};
    if (projected && road_.surely_contains(pr.s, pr.d, box, road_allowance)) continue;
    if (!road_.contains(path_, ego, 4, s_hint, road_allowance))
      return failed(VerifyCheck::OffRoad, static_cast<std::int32_t>(i));
  }
  // 7. The traffic rules: the posted limits and the closed stop lines.
  if (const VerifyResult r = check_rules(t, now.rules, path_, footprint_.half_length, config_.rules); !r.ok()) return r;
  // 8. Motion that the speeds explain (last: a trajectory bent into an obstacle or off the
  // road is reported as what it runs into).
  return check_motion(t, tol);
}

const char* to_string(VerifyCheck c) {
  switch (c) {
    case VerifyCheck::None: return "None";
    case VerifyCheck::Shape: return "Shape";
    case VerifyCheck::NotFinite: return "NotFinite";
    case VerifyCheck::Time: return "Time";
    case VerifyCheck::Stale: return "Stale";
    case VerifyCheck::Start: return "Start";
    case VerifyCheck::Velocity: return "Velocity";
    case VerifyCheck::Acceleration: return "Acceleration";
    case VerifyCheck::Curvature: return "Curvature";
    case VerifyCheck::CurvatureRate: return "CurvatureRate";
    case VerifyCheck::YawRate: return "YawRate";
    case VerifyCheck::Friction: return "Friction";
    case VerifyCheck::Collision: return "Collision";
    case VerifyCheck::OffRoad: return "OffRoad";
    case VerifyCheck::Motion: return "Motion";
    case VerifyCheck::SpeedLimit: return "SpeedLimit";
    case VerifyCheck::StopLine: return "StopLine";
    case VerifyCheck::Count: break;
  }
  return "Unknown";
}

}  // namespace rtplan
