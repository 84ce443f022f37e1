#include "rtplan/collision_checker.hpp"

#include <cmath>

#include "rtplan/frenet.hpp"
#include "rtplan/geometry.hpp"
#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

/// The ego box swept over [t_{i-1}, t_i] (i = 0: the footprint at t_0) from the footprint
/// corners at t_i (pts[0..3]) and t_{i-1} (pts[4..7]).
OrientedBox swept_ego_box(const CandidateGeometry& g, std::size_t i, const FootprintSpec& spec, const Point2 pts[8]) {
  if (i == 0) return enclosing_box(pts, 4, g.hx[0], g.hy[0]);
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

void reference_points(const ReferencePath& path, const LongitudinalProfiles& lon, std::size_t p, RefPoint* out) {
  for (std::size_t i = 0; i < lon.points; ++i) out[i] = path.eval(lon.s[p][i]);
}

void candidate_geometry(const RefPoint* refs, const LongitudinalProfiles& lon, std::size_t p,
                        const LateralProfiles& lat, std::size_t q, CandidateGeometry& out) {
  out.points = lon.points;
  for (std::size_t i = 0; i < lon.points; ++i) {
    const RefPoint& r = refs[i];
    const FrenetKinematics k = frenet_kinematics(r, lon.s_dot[p][i], lon.s_ddot[p][i], lon.inv_s_dot[p][i],
                                                 lat.d[q][i], lat.d_dot[q][i], lat.d_ddot[q][i]);
    set_geometry_point(out, i, r, lon.s[p][i], lat.d[q][i], k);
  }
}

void candidate_geometry(const RefPoint* refs, const LongitudinalProfiles& lon, std::size_t p,
                        const ArcLengthLateral& lat, CandidateGeometry& out) {
  out.points = lon.points;
  for (std::size_t i = 0; i < lon.points; ++i) {
    const RefPoint& r = refs[i];
    const FrenetKinematics k =
        frenet_kinematics_s(r, lon.s_dot[p][i], lon.s_ddot[p][i], lat.d[i], lat.d_prime[i], lat.d_pprime[i]);
    set_geometry_point(out, i, r, lon.s[p][i], lat.d[i], k);
  }
}

void footprint_corners(const CandidateGeometry& g, std::size_t i, const FootprintSpec& spec, Point2 out[4]) {
  box_corners({g.x[i], g.y[i], g.hx[i], g.hy[i], spec.half_length, spec.half_width}, out);
}

namespace {

/// The swept footprints of steps [first, last) into `ego` and `er` (their circumradii), and
/// into `near` the relevant obstacles whose chunk circle `chunk` meets the circle around
/// them (ascending, so the step-by-step tests keep the index order); returns their count.
/// Conservative: an obstacle left out is farther from every step's footprint circle than
/// its own step circles reach.
std::size_t sweep_chunk(const CandidateGeometry& g, const FootprintSpec& spec, std::size_t first, std::size_t last,
                        const ObstacleSet& obstacles, std::size_t chunk, OrientedBox* ego, double* er,
                        std::uint16_t* near) {
  double lo_x = kInfinity, hi_x = -kInfinity, lo_y = kInfinity, hi_y = -kInfinity;
  Point2 pts[8];  // the corners at t_i, then at t_{i-1}: each step's are the next one's "before"
  if (first > 0) footprint_corners(g, first - 1, spec, pts);
  for (std::size_t i = first; i < last; ++i) {
    for (int c = 0; c < 4; ++c) pts[4 + c] = pts[c];
    footprint_corners(g, i, spec, pts);
    OrientedBox& b = ego[i - first];
    b = swept_ego_box(g, i, spec, pts);
    er[i - first] = std::sqrt(b.half_length * b.half_length + b.half_width * b.half_width);
    lo_x = b.cx < lo_x ? b.cx : lo_x;
    hi_x = b.cx > hi_x ? b.cx : hi_x;
    lo_y = b.cy < lo_y ? b.cy : lo_y;
    hi_y = b.cy > hi_y ? b.cy : hi_y;
  }
  const double x = 0.5 * (lo_x + hi_x), y = 0.5 * (lo_y + hi_y);
  double r = 0.0;
  for (std::size_t i = first; i < last; ++i) {
    const OrientedBox& b = ego[i - first];
    const double e = std::sqrt((b.cx - x) * (b.cx - x) + (b.cy - y) * (b.cy - y)) + er[i - first];
    r = e > r ? e : r;
  }
  std::size_t count = 0;
  for (std::size_t k = 0; k < obstacles.count; ++k) {
    const double ro = obstacles.chunk_r[k][chunk];
    if (!obstacles.relevant[k] || ro < 0.0) continue;
    const double dx = obstacles.chunk_x[k][chunk] - x, dy = obstacles.chunk_y[k][chunk] - y, rr = ro + r;
    if (dx * dx + dy * dy <= rr * rr) near[count++] = static_cast<std::uint16_t>(k);
  }
  return count;
}

}  // namespace

CollisionResult check_collisions(const CandidateGeometry& g, ObstacleSet& obstacles, const Road& road,
                                 const ReferencePath& path, const FootprintSpec& spec) {
  CollisionResult res;
  OrientedBox ego[kBroadChunk];
  double er[kBroadChunk];
  std::uint16_t near[kMaxObstacles];
  for (std::size_t first = 0; first < g.points; first += kBroadChunk) {
    const std::size_t last = first + kBroadChunk < g.points ? first + kBroadChunk : g.points;
    // 1. Broad phase, first stage: the obstacles near this chunk of steps at all.
    const std::size_t near_count = obstacles.relevant_count == 0
                                       ? 0
                                       : sweep_chunk(g, spec, first, last, obstacles, first / kBroadChunk, ego, er, near);
    for (std::size_t i = first; i < last; ++i) {
      // 2. Per step: bounding circles, then the exact shapes.
      for (std::size_t j = 0; j < near_count; ++j) {
        const std::size_t k = near[j];
        const SweptShape& circle = obstacles.swept[k][i];
        if (circle.br < 0.0) continue;  // the obstacle does not exist at this step
        const OrientedBox& box = ego[i - first];
        const double dx = circle.bx - box.cx, dy = circle.by - box.cy, r = circle.br + er[i - first];
        if (dx * dx + dy * dy > r * r) continue;  // bounding circles apart
        ++res.narrow_tests;
        if (shapes_meet(box, obstacles.swept_shape(k, i))) {
          res.reason = RejectReason::Collision;
          res.step = static_cast<std::uint8_t>(i);
          res.obstacle = static_cast<std::int32_t>(k);
          return res;
        }
      }
      // 3. The road: the quick check, the corner projections where it cannot tell.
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
  }
  return res;
}

}  // namespace rtplan
