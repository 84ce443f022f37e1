#include "rtplan/collision_checker.hpp"

#include <cstring>

#include <bit>
#include <cmath>
#include <cstdint>

#include "rtplan/dispatch.hpp"
#include "rtplan/vector_count.hpp"
#include "rtplan/frenet.hpp"
#include "rtplan/geometry.hpp"
#include "rtplan/portable_math.hpp"
#include "rtplan/swept_footprints.hpp"

namespace rtplan {
namespace {

/// Added to the ego's chunk circle [m]: it covers the rounding of its centre and radius.
constexpr double kChunkCircleSlack = 1e-6;
/// A box grown by g on each side has a circumradius at most g sqrt(2) larger.
constexpr double kSqrt2 = 1.4142135623730951;

bool shapes_meet(const OrientedBox& ego, const SweptShape& obs) {
  if (!obs.capsule) return boxes_intersect(ego, obs.box);
  Point2 corners[4];
  box_corners(ego, corners);
  return capsule_intersects_polygon({obs.box.cx, obs.box.cy}, {obs.box.ux, obs.box.uy}, obs.box.half_width, corners, 4);
}

/// Point i of the geometry from the path point r, the offset d and the kinematics k.
inline void set_geometry_point(CandidateGeometry& out, std::size_t i, const RefPoint& r, double s, double d,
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

/// The path point of profile p at step i: the shared positions and the profile's frame.
inline RefPoint profile_point(const ProfilePositions& refs, const LongitudinalProfiles& lon, std::size_t p,
                              std::size_t i) {
  return {refs.x[i], refs.y[i], 0.0, lon.ref_cos[p][i], lon.ref_sin[p][i], lon.ref_kappa[p][i], lon.ref_dkappa[p][i]};
}

/// Whether ego and obstacle k still meet in step i when both are seen in the same step:
/// the ego's footprint at t_i, grown by what its turn and its path's bend over the step
/// can add, against the obstacle's motion relative to the ego's over the step. Called
/// where the two swept shapes meet; those hold each one's motion over the whole step, so
/// a car closely behind or ahead in the same lane meets them though it never comes near.
bool meet_in_step(const CandidateGeometry& g, const FootprintSpec& spec, const ObstacleSet& obstacles, std::size_t k,
                  std::size_t i) {
  if (i == 0) return true;  // the swept shapes are the footprints at t_0 then
  // An obstacle that stands over the step sweeps nothing: the ego's swept box against it
  // is already what happens in the step.
  if (obstacles.cx[k][i] == obstacles.cx[k][i - 1] && obstacles.cy[k][i] == obstacles.cy[k][i - 1]) return true;
  const double dx = g.x[i] - g.x[i - 1], dy = g.y[i] - g.y[i - 1];
  const double c = g.hx[i - 1] * g.hx[i] + g.hy[i - 1] * g.hy[i];
  const double radius = std::sqrt(spec.half_length * spec.half_length + spec.half_width * spec.half_width);
  // As the ego's swept box grows (sweep_steps): the bulge of its turn, the sagitta of its path.
  const double bulge = radius * (1.0 - std::sqrt(std::fabs(0.5 * (1.0 + c))));
  const double k0 = std::fabs(g.kappa[i - 1]), k1 = std::fabs(g.kappa[i]);
  const double k_step = (k0 > k1 ? k0 : k1) + spec.kappa_step;
  const double kappa = k_step < spec.kappa_max ? k_step : spec.kappa_max;
  const double grow = bulge + kappa * (dx * dx + dy * dy) * 0.125;
  const OrientedBox ego{g.x[i], g.y[i], g.hx[i], g.hy[i], spec.half_length + grow, spec.half_width + grow};
  // Touching at t_i itself settles it without the relative sweep; bounding circles apart
  // (the obstacle's radius about its relative motion's midpoint) settle the opposite.
  OrientedBox at_i;
  if (obstacles.rectangle_at(k, i, at_i) && boxes_intersect(ego, at_i)) return true;
  if (i > obstacles.input_first_step(k)) {
    const double ax = obstacles.cx[k][i - 1] + dx, ay = obstacles.cy[k][i - 1] + dy;
    const double hx = 0.5 * (obstacles.cx[k][i] - ax), hy = 0.5 * (obstacles.cy[k][i] - ay);
    const double mx = ax + hx - g.x[i], my = ay + hy - g.y[i];
    const double r = obstacles.radius[k] + std::sqrt(hx * hx + hy * hy) + radius + grow * kSqrt2;
    if (mx * mx + my * my > r * r) return false;
  }
  return shapes_meet(ego, obstacles.relative_swept_shape(k, i, dx, dy));
}

}  // namespace

void reference_positions(const ReferencePath& path, const LongitudinalProfiles& lon, std::size_t p,
                         ProfilePositions& out) {
  path.eval_positions(lon.s[p], lon.points, out.x, out.y, kMaxPoints);
}

namespace {

/// candidate_geometry's loop over raw arrays: restrict parameters (GCC honours those, not
/// restrict locals beyond its alias-check limit), so it vectorises.
RTPLAN_KERNEL void geometry_kernel(std::size_t n, const double* __restrict rx, const double* __restrict ry,
                                   const double* __restrict rc, const double* __restrict rs,
                                   const double* __restrict rk, const double* __restrict rdk,
                                   const double* __restrict sd, const double* __restrict sdd,
                                   const double* __restrict isd, const double* __restrict s,
                                   const double* __restrict d, const double* __restrict dd,
                                   const double* __restrict ddd, double* __restrict x, double* __restrict y,
                                   double* __restrict hx, double* __restrict hy, double* __restrict kappa,
                                   double* __restrict rel_sin, double* __restrict rel_cos, double* __restrict s_out,
                                   double* __restrict d_out) {
  for (std::size_t i = 0; i < n; ++i) {
    s_out[i] = s[i];  // copied here: a loop of its own does not vectorise (aliasing)
    d_out[i] = d[i];
    const RefPoint r{rx[i], ry[i], 0.0, rc[i], rs[i], rk[i], rdk[i]};
    const FrenetKinematics k = frenet_kinematics(r, sd[i], sdd[i], isd[i], d[i], dd[i], ddd[i]);
    const double ih = 1.0 / std::sqrt(k.q * k.q + k.dp * k.dp);
    x[i] = r.x - d[i] * r.sin_theta;
    y[i] = r.y + d[i] * r.cos_theta;
    hx[i] = (r.cos_theta * k.q - r.sin_theta * k.dp) * ih;
    hy[i] = (r.sin_theta * k.q + r.cos_theta * k.dp) * ih;
    kappa[i] = k.kappa;
    rel_sin[i] = k.dp * ih;  // the heading (q, d') in the path's frame
    rel_cos[i] = k.q * ih;
  }
}

}  // namespace

void candidate_geometry(const ProfilePositions& refs, const LongitudinalProfiles& lon, std::size_t p,
                        const LateralProfiles& lat, std::size_t q, CandidateGeometry& out) {
  const std::size_t n = lon.points;
  out.points = n;
  geometry_kernel(vector_count(n), refs.x, refs.y, lon.ref_cos[p], lon.ref_sin[p], lon.ref_kappa[p],
                  lon.ref_dkappa[p], lon.s_dot[p], lon.s_ddot[p], lon.inv_s_dot[p], lon.s[p], lat.d[q],
                  lat.d_dot[q], lat.d_ddot[q], out.x, out.y, out.hx, out.hy, out.kappa, out.rel_sin, out.rel_cos,
                  out.s, out.d);
}

void candidate_geometry(const ProfilePositions& refs, const LongitudinalProfiles& lon, std::size_t p,
                        const ArcLengthLateral& lat, CandidateGeometry& out) {
  out.points = lon.points;
  for (std::size_t i = 0; i < lon.points; ++i) {
    const RefPoint r = profile_point(refs, lon, p, i);
    const FrenetKinematics k =
        frenet_kinematics_s(r, lon.s_dot[p][i], lon.s_ddot[p][i], lat.d[i], lat.d_prime[i], lat.d_pprime[i]);
    set_geometry_point(out, i, r, lon.s[p][i], lat.d[i], k);
  }
}

void footprint_corners(const CandidateGeometry& g, std::size_t i, const FootprintSpec& spec, Point2 out[4]) {
  box_corners({g.x[i], g.y[i], g.hx[i], g.hy[i], spec.half_length, spec.half_width}, out);
}

namespace {

/// The smallest and the largest of v[0..8): a tree of element-wise steps (they vectorise;
/// a running minimum does not).
[[gnu::always_inline]] inline void chunk_extremes(const double* v, double& lo, double& hi) {
  static_assert(kBroadChunk == 8, "the tree halves 8 entries three times");
  double a[4], b[4];
  for (std::size_t l = 0; l < 4; ++l) {
    a[l] = v[l] < v[l + 4] ? v[l] : v[l + 4];
    b[l] = v[l] > v[l + 4] ? v[l] : v[l + 4];
  }
  for (std::size_t l = 0; l < 2; ++l) {
    a[l] = a[l] < a[l + 2] ? a[l] : a[l + 2];
    b[l] = b[l] > b[l + 2] ? b[l] : b[l + 2];
  }
  lo = a[0] < a[1] ? a[0] : a[1];
  hi = b[0] > b[1] ? b[0] : b[1];
}

/// The relevant obstacles whose chunk circle `chunk` meets the circle around the swept
/// footprints `ego` of that chunk, into `near` (ascending, so the step-by-step tests keep
/// the index order); returns their count. Conservative: an obstacle left out is farther
/// from every step's footprint circle than its own step circles reach.
RTPLAN_KERNEL std::size_t near_obstacles(const SweptFootprints& ego, const ObstacleSet& obstacles,
                                         std::size_t chunk, std::uint16_t* near) {
  // The circle about the centres' bounding box: its half diagonal plus the largest
  // footprint circle holds every step's footprint circle (one square root, where the
  // smallest such circle about that centre takes one per step; the per-step tests decide).
  // The entries of a short chunk are padded with its first (SweptFootprints), so the
  // extremes are over all kBroadChunk entries.
  double lo_x = 0.0, hi_x = 0.0, lo_y = 0.0, hi_y = 0.0, lo_r = 0.0, r_max = 0.0;
  chunk_extremes(ego.cx, lo_x, hi_x);
  chunk_extremes(ego.cy, lo_y, hi_y);
  chunk_extremes(ego.radius, lo_r, r_max);
  const double x = 0.5 * (lo_x + hi_x), y = 0.5 * (lo_y + hi_y);
  const double hx = 0.5 * (hi_x - lo_x), hy = 0.5 * (hi_y - lo_y);
  const double r = std::sqrt(hx * hx + hy * hy) + r_max + kChunkCircleSlack;
  // The test over every relevant obstacle (one absent throughout the chunk has r < 0) as
  // the bits of one word (kMaxObstacles <= 64), then the list in index order (the
  // relevant ones are ascending).
  static_assert(kMaxObstacles <= 64, "one bit per obstacle in a 64-bit word");
  const std::size_t n = obstacles.relevant_count;
  const double* __restrict cx = obstacles.chunk_x[chunk];
  const double* __restrict cy = obstacles.chunk_y[chunk];
  const double* __restrict cr = obstacles.chunk_r[chunk];
  std::uint64_t bits = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const double dx = cx[j] - x, dy = cy[j] - y, rr = cr[j] + r;
    bits |= static_cast<std::uint64_t>((cr[j] >= 0.0) & (dx * dx + dy * dy <= rr * rr)) << j;
  }
  std::size_t found = 0;
  for (; bits != 0; bits &= bits - 1)
    near[found++] = obstacles.relevant_index[static_cast<std::size_t>(std::countr_zero(bits))];
  return found;
}

/// True when every one of the n flags (1: settled, 0: not) is set; a sum of ones is exact.
inline bool all_settled(const double* sure, std::size_t n) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += sure[i];
  return sum == static_cast<double>(n);
}

/// True when the footprint at step i of `g` lies within `road`, where the profile's shared
/// look-ups could not tell: the quick check on its own look-ups, then the corner projections.
bool road_holds(const CandidateGeometry& g, std::size_t i, const Road& road, const ReferencePath& path,
                const FootprintSpec& spec) {
  const FootprintInFrame box{spec.half_length, spec.half_width, g.rel_sin[i], g.rel_cos[i]};
  if (road.surely_contains(g.s[i], g.d[i], box, spec.road_tolerance)) return true;
  Point2 corners[4];
  footprint_corners(g, i, spec, corners);
  return road.contains_near(path, corners, 4, g.s[i], g.d[i], box, spec.road_tolerance);
}

/// Whether steps i and j of `g` give the road check the same inputs, bit for bit (a standing
/// or creeping candidate: its verdict is known then, with no second corner projection).
bool same_road_inputs(const CandidateGeometry& g, std::size_t i, std::size_t j) {
  const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  return same(g.x[i], g.x[j]) && same(g.y[i], g.y[j]) && same(g.hx[i], g.hx[j]) && same(g.hy[i], g.hy[j]) &&
         same(g.s[i], g.s[j]) && same(g.d[i], g.d[j]) && same(g.rel_sin[i], g.rel_sin[j]) && same(g.rel_cos[i], g.rel_cos[j]);
}

}  // namespace

CollisionResult check_collisions(const CandidateGeometry& g, ObstacleSet& obstacles, const Road& road,
                                 const ReferencePath& path, const FootprintSpec& spec, RoadStretches& stretches) {
  CollisionResult res;
  SweptFootprints ego;
  std::uint16_t near[kMaxObstacles];
  // The road's quick check of every step at once, on the look-ups the profile shares (at
  // once: made chunk by chunk they cost more than the early failures save, measured).
  double road_sure[kMaxPoints];
  if (road.enabled()) {
    stretches.make(road, g.s, g.points, spec.half_length, spec.half_width);
    stretches.contain(g.points, g.d, g.rel_sin, g.rel_cos, spec.half_length, spec.half_width, spec.road_tolerance,
                      road_sure);
  }
  std::size_t held = kMaxPoints;  // the last step whose corners were projected, and held
  for (std::size_t first = 0; first < g.points; first += kBroadChunk) {
    const std::size_t last = first + kBroadChunk < g.points ? first + kBroadChunk : g.points;
    // 1. Broad phase, first stage: the obstacles near this chunk of steps at all.
    std::size_t near_count = 0;
    if (obstacles.relevant_count > 0) {
      sweep_footprints(g, spec, first, last, ego);
      near_count = near_obstacles(ego, obstacles, first / kBroadChunk, near);
    }
    // A chunk without near obstacles whose steps the road's quick check all settled has
    // nothing left to test step by step.
    if (near_count == 0 && (!road.enabled() || all_settled(road_sure + first, last - first))) continue;
    for (std::size_t i = first; i < last; ++i) {
      // 2. Per step: bounding circles, then the exact shapes.
      for (std::size_t j = 0; j < near_count; ++j) {
        const std::size_t k = near[j];
        const double br = obstacles.step_r[k][i];
        if (br < 0.0) continue;  // the obstacle does not exist at this step
        const double dx = obstacles.step_x[k][i] - ego.cx[i - first], dy = obstacles.step_y[k][i] - ego.cy[i - first];
        const double r = br + ego.radius[i - first];
        if (dx * dx + dy * dy > r * r) continue;  // bounding circles apart
        ++res.narrow_tests;
        if (shapes_meet(ego.box(g, i - first), obstacles.swept_shape(k, i)) && meet_in_step(g, spec, obstacles, k, i)) {
          res.reason = RejectReason::Collision;
          res.step = static_cast<std::uint8_t>(i);
          res.obstacle = static_cast<std::int32_t>(k);
          return res;
        }
      }
      // 3. The road: the quick check, the corner projections where it cannot tell.
      if (road.enabled() && !(road_sure[i] > 0.0) && !(held < kMaxPoints && same_road_inputs(g, i, held))) {
        ++res.road_projections;
        if (!road_holds(g, i, road, path, spec)) {
          res.reason = RejectReason::OffRoad;
          res.step = static_cast<std::uint8_t>(i);
          return res;
        }
        held = i;
      }
    }
  }
  return res;
}

}  // namespace rtplan
