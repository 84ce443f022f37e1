#include "rtplan/collision_checker.hpp"

#include <cmath>

#include "rtplan/frenet.hpp"
#include "rtplan/geometry.hpp"

namespace rtplan {
namespace {

/// The ego box swept over [t_{i-1}, t_i] (i = 0: the footprint at t_0).
OrientedBox swept_ego_box(const CandidateGeometry& g, std::size_t i, const FootprintSpec& spec) {
  Point2 pts[8];
  footprint_corners(g, i, spec, pts);
  if (i == 0) return enclosing_box(pts, 4, g.hx[0], g.hy[0]);
  footprint_corners(g, i - 1, spec, pts + 4);
  OrientedBox box = enclosing_box(pts, 8, g.hx[i], g.hy[i]);
  const double radius = std::sqrt(spec.half_length * spec.half_length + spec.half_width * spec.half_width);
  const double cos_dth = g.hx[i - 1] * g.hx[i] + g.hy[i - 1] * g.hy[i];
  const double bulge = radius * (1.0 - std::sqrt(std::fmax(0.0, 0.5 * (1.0 + cos_dth))));
  const double dx = g.x[i] - g.x[i - 1], dy = g.y[i] - g.y[i - 1];
  const double kappa = std::fmax(std::fabs(g.kappa[i - 1]), std::fabs(g.kappa[i])) + spec.kappa_step;
  const double sagitta = kappa * (dx * dx + dy * dy) * 0.125;
  box.half_length += bulge + sagitta;
  box.half_width += bulge + sagitta;
  return box;
}

bool shapes_meet(const OrientedBox& ego, const SweptShape& obs) {
  Point2 corners[4];
  box_corners(ego, corners);
  if (obs.capsule) return capsule_intersects_polygon({obs.box.cx, obs.box.cy}, {obs.box.ux, obs.box.uy}, obs.box.half_width, corners, 4);
  Point2 other[4];
  box_corners(obs.box, other);
  return polygons_intersect(corners, 4, other, 4);
}

/// Point i of the geometry from the path point r, the offset d and the kinematics k.
void set_geometry_point(CandidateGeometry& out, std::size_t i, const RefPoint& r, double s, double d,
                        const FrenetKinematics& k) {
  const double ih = 1.0 / std::sqrt(k.q * k.q + k.dp * k.dp);
  out.x[i] = r.x - d * r.sin_theta;
  out.y[i] = r.y + d * r.cos_theta;
  out.hx[i] = (r.cos_theta * k.q - r.sin_theta * k.dp) * ih;
  out.hy[i] = (r.sin_theta * k.q + r.cos_theta * k.dp) * ih;
  out.kappa[i] = k.kappa;
  out.s[i] = s;
  out.d[i] = d;
  out.rel_sin[i] = k.dp * ih;  // the heading (q, d') in the path's frame
  out.rel_cos[i] = k.q * ih;
}

}  // namespace

void candidate_geometry(const ReferencePath& path, const LongitudinalProfiles& lon, std::size_t p,
                        const LateralProfiles& lat, std::size_t q, CandidateGeometry& out) {
  out.points = lon.points;
  for (std::size_t i = 0; i < lon.points; ++i) {
    const RefPoint r = path.eval(lon.s[p][i]);
    const FrenetKinematics k = frenet_kinematics(r, lon.s_dot[p][i], lon.s_ddot[p][i], lon.inv_s_dot[p][i],
                                                 lat.d[q][i], lat.d_dot[q][i], lat.d_ddot[q][i]);
    set_geometry_point(out, i, r, lon.s[p][i], lat.d[q][i], k);
  }
}

void candidate_geometry(const ReferencePath& path, const LongitudinalProfiles& lon, std::size_t p,
                        const ArcLengthLateral& lat, CandidateGeometry& out) {
  out.points = lon.points;
  for (std::size_t i = 0; i < lon.points; ++i) {
    const RefPoint r = path.eval(lon.s[p][i]);
    const FrenetKinematics k =
        frenet_kinematics_s(r, lon.s_dot[p][i], lon.s_ddot[p][i], lat.d[i], lat.d_prime[i], lat.d_pprime[i]);
    set_geometry_point(out, i, r, lon.s[p][i], lat.d[i], k);
  }
}

void footprint_corners(const CandidateGeometry& g, std::size_t i, const FootprintSpec& spec, Point2 out[4]) {
  box_corners({g.x[i], g.y[i], g.hx[i], g.hy[i], spec.half_length, spec.half_width}, out);
}

CollisionResult check_collisions(const CandidateGeometry& g, ObstacleSet& obstacles, const Road& road,
                                 const ReferencePath& path, const FootprintSpec& spec) {
  CollisionResult res;
  for (std::size_t i = 0; i < g.points; ++i) {
    const OrientedBox ego = swept_ego_box(g, i, spec);
    const double er = std::sqrt(ego.half_length * ego.half_length + ego.half_width * ego.half_width);
    for (std::size_t k = 0; k < obstacles.count; ++k) {
      if (!obstacles.relevant[k]) continue;
      const SweptShape& circle = obstacles.swept[k][i];
      if (circle.br < 0.0) continue;  // the obstacle does not exist at this step
      const double dx = circle.bx - ego.cx, dy = circle.by - ego.cy, r = circle.br + er;
      if (dx * dx + dy * dy > r * r) continue;  // broad phase: bounding circles apart
      ++res.narrow_tests;
      if (shapes_meet(ego, obstacles.swept_shape(k, i))) {
        res.reason = RejectReason::Collision;
        res.step = static_cast<std::uint8_t>(i);
        res.obstacle = static_cast<std::int32_t>(k);
        return res;
      }
    }
    if (road.enabled() &&
        !road.surely_contains(g.s[i], g.d[i], {spec.half_length, spec.half_width, g.rel_sin[i], g.rel_cos[i]},
                              spec.road_tolerance)) {
      Point2 corners[4];
      footprint_corners(g, i, spec, corners);
      if (!road.contains(path, corners, 4, g.s[i], spec.road_tolerance)) {
        res.reason = RejectReason::OffRoad;
        res.step = static_cast<std::uint8_t>(i);
        return res;
      }
    }
  }
  return res;
}

}  // namespace rtplan
