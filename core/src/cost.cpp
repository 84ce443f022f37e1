#include "rtplan/cost.hpp"

#include <cmath>
#include <cstdint>

#include "rtplan/capacity.hpp"
#include "rtplan/longitudinal_profiles.hpp"
#include "rtplan/obstacle_set.hpp"
#include "rtplan/dispatch.hpp"
#include "rtplan/power_abs.hpp"
#include "rtplan/portable_math.hpp"


namespace rtplan {

double trapezoid(const double* f, std::size_t n, double dt) {
  if (n < 2) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += f[i];
  return dt * (sum - 0.5 * (f[0] + f[n - 1]));
}

double sum_squares(const double* f, std::size_t n) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += f[i] * f[i];
  return sum;
}

double weighted_total(const CostTerms& t, const CostConfig& c) {
  return c.w_ref * t.ref + c.w_vel * t.vel + c.w_lat_acc * t.lat_acc + c.w_lon_acc * t.lon_acc +
         c.w_lon_jerk * t.lon_jerk + c.w_lat_jerk * t.lat_jerk + c.w_prox * t.prox + c.w_target * t.target +
         c.w_goal * t.goal + c.w_goal_miss * static_cast<double>(t.goal_missed) +
         c.w_goal_hold * static_cast<double>(t.goal_hold) + c.w_goal_stay * static_cast<double>(t.goal_left);
}

namespace {
/// Added to the gaps beyond which proximity_cost skips a chunk [m].
constexpr double kProxSkipSlack = 1e-6;
static_assert(kMaxChunks <= 32, "a chunk mask must fit in uint32_t");

/// The range [lo, hi] of v[0..n) (one min and one max instruction per value); inlined, so
/// that a whole chunk's constant n unrolls.
[[gnu::always_inline]] inline void value_range(const double* v, std::size_t n, double& lo, double& hi) {
  double l = kInfinity, h = -kInfinity;
  for (std::size_t i = 0; i < n; ++i) {
    l = v[i] < l ? v[i] : l;
    h = v[i] > h ? v[i] : h;
  }
  lo = l;
  hi = h;
}

/// The range [lo[c], hi[c]] of v over each chunk c of kBroadChunk steps; returns the count.
inline std::size_t chunk_ranges(const double* v, std::size_t n, double* lo, double* hi) {
  const std::size_t chunks = (n + kBroadChunk - 1) / kBroadChunk;
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t first = c * kBroadChunk;
    if (first + kBroadChunk <= n)
      value_range(v + first, kBroadChunk, lo[c], hi[c]);
    else
      value_range(v + first, n - first, lo[c], hi[c]);
  }
  return chunks;
}
}  // namespace

namespace {
/// Adds to acc[i], i < n, the proximity term of one obstacle: max(0, prox - clearance)^2 of
/// the boxes' signed distance (outside, the length of the positive gaps; inside, both gaps
/// negative, the larger gap). Inlined, so that a constant n unrolls into vector code.
[[gnu::always_inline]] inline void add_proximity(const double* __restrict s, const double* __restrict d,
                                                 const double* __restrict os, const double* __restrict od,
                                                 std::size_t n, double hl, double hw, double prox_distance,
                                                 double* __restrict acc) {
  for (std::size_t i = 0; i < n; ++i) {
    const double gs = std::fabs(s[i] - os[i]) - hl, gd = std::fabs(d[i] - od[i]) - hw;
    const double ps = gs > 0.0 ? gs : 0.0, pd = gd > 0.0 ? gd : 0.0;
    const double inside = gs > gd ? gs : gd;
    const double clearance = std::sqrt(ps * ps + pd * pd) + (inside < 0.0 ? inside : 0.0);
    const double deficit = prox_distance - clearance;
    acc[i] += deficit > 0.0 ? deficit * deficit : 0.0;
  }
}
}  // namespace

void proximity_chunks(const double* s, std::size_t n, const ObstacleSet& obs, double ego_half_length,
                      double prox_distance, ProximityNear& out) {
  double s_lo[kMaxChunks], s_hi[kMaxChunks];
  const std::size_t chunks = chunk_ranges(s, n, s_lo, s_hi);
  out.count = 0;
  for (std::size_t k = 0; k < obs.count; ++k) {
    const double hl = obs.half_length[k] + ego_half_length;
    const double margin = prox_distance + hl;
    if (n == 0 || !obs.relevant[k] || s[n - 1] < obs.s_lo[k] - margin || s[0] > obs.s_hi[k] + margin) continue;
    // A chunk whose s range stays farther from the obstacle's than prox_distance beyond
    // the half extents adds exactly 0 at every step. The slack keeps "exactly" exact under
    // rounding (prox_distance + hl - hl need not be prox_distance).
    const double s_gap = margin + kProxSkipSlack;
    std::uint32_t mask = 0;
    for (std::size_t c = 0; c < chunks; ++c)
      if (!(s_lo[c] - obs.chunk_s_hi[k][c] >= s_gap || obs.chunk_s_lo[k][c] - s_hi[c] >= s_gap))
        mask |= std::uint32_t{1} << c;
    out.index[out.count] = static_cast<std::uint16_t>(k);
    out.mask[out.count] = mask;
    out.count += mask != 0 ? 1 : 0;
  }
}

void ProximityChunks::prepare(const LongitudinalProfiles& lon, const ObstacleSet& obs, double ego_half_length,
                              double prox_distance) {
  reset(lon.count);
  for (std::size_t p = 0; p < lon.count; ++p) ensure(p, lon, obs, ego_half_length, prox_distance);
}

void ProximityChunks::reset(std::size_t count) {
  for (std::size_t p = 0; p < count; ++p) ready[p] = false;
}

void ProximityChunks::ensure(std::size_t p, const LongitudinalProfiles& lon, const ObstacleSet& obs,
                             double ego_half_length, double prox_distance) {
  if (ready[p]) return;
  proximity_chunks(lon.s[p], lon.points, obs, ego_half_length, prox_distance, near[p]);
  ready[p] = true;
}

RTPLAN_KERNEL double proximity_cost(const double* s, const double* d, std::size_t n, const ObstacleSet& obs,
                                   double ego_half_length, double ego_half_width, double prox_distance,
                                   const ProximityNear& near) {
  if (n == 0 || prox_distance <= 0.0 || near.count == 0) return 0.0;  // adds exactly 0
  // Per-point sums over the obstacles (a loop without a reduction vectorises), then one
  // sum over the points: a fixed order, so the result is the same on every target.
  double acc[kMaxPoints];
  for (std::size_t i = 0; i < n; ++i) acc[i] = 0.0;
  // The candidate's d range per chunk of steps (ObstacleSet's chunks); the s side is the
  // longitudinal profile's, in `near`.
  double d_lo[kMaxChunks], d_hi[kMaxChunks];
  const std::size_t chunks = chunk_ranges(d, n, d_lo, d_hi);
  for (std::size_t j = 0; j < near.count; ++j) {
    const std::size_t k = near.index[j];
    const std::uint32_t chunks_near = near.mask[j];
    const double hl = obs.half_length[k] + ego_half_length, hw = obs.half_width[k] + ego_half_width;
    const double d_gap = prox_distance + hw + kProxSkipSlack;
    const double* os = obs.s[k];
    const double* od = obs.d[k];
    for (std::size_t c = 0; c < chunks; ++c) {
      // A chunk whose s or d range stays too far from the obstacle's adds exactly 0.
      if (!(chunks_near >> c & 1U) || d_lo[c] - obs.chunk_d_hi[k][c] >= d_gap ||
          obs.chunk_d_lo[k][c] - d_hi[c] >= d_gap)
        continue;
      // A whole chunk is a loop of a fixed count, which compiles to straight vector code.
      const std::size_t first = c * kBroadChunk;
      if (first + kBroadChunk <= n)
        add_proximity(s + first, d + first, os + first, od + first, kBroadChunk, hl, hw, prox_distance, acc + first);
      else
        add_proximity(s + first, d + first, os + first, od + first, n - first, hl, hw, prox_distance, acc + first);
    }
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += acc[i];
  return sum;
}

double proximity_cost(const double* s, const double* d, std::size_t n, const ObstacleSet& obs, double ego_half_length,
                      double ego_half_width, double prox_distance) {
  if (n == 0 || prox_distance <= 0.0 || obs.relevant_count == 0) return 0.0;
  ProximityNear near;
  proximity_chunks(s, n, obs, ego_half_length, prox_distance, near);
  return proximity_cost(s, d, n, obs, ego_half_length, ego_half_width, prox_distance, near);
}

RTPLAN_KERNEL void kinematic_costs(const double* v, const double* a, const double* kappa, std::size_t n, double dt,
                     double v_des, int p, CostTerms& terms) {
  if (n == 0) return;
  // Two interleaved partial sums (even and odd points) so the compiler can pair them in
  // one vector register; the order of additions is fixed, so results stay bit-identical.
  double vel[2] = {0.0, 0.0};
  double lat[2] = {0.0, 0.0};
  double lon[2] = {0.0, 0.0};
  std::size_t i = 0;
  for (; i + 1 < n; i += 2) {
    for (std::size_t l = 0; l < 2; ++l) {
      const double e = v[i + l] - v_des;
      const double a_lat = kappa[i + l] * v[i + l] * v[i + l];
      vel[l] += e * e;
      lat[l] += a_lat * a_lat;
      lon[l] += a[i + l] * a[i + l];
    }
  }
  if (i < n) {
    const double e = v[i] - v_des;
    const double a_lat = kappa[i] * v[i] * v[i];
    vel[0] += e * e;
    lat[0] += a_lat * a_lat;
    lon[0] += a[i] * a[i];
  }
  if (p != 2) {  // rare: a general integer power of |v - v_des|
    vel[0] = vel[1] = 0.0;
    for (std::size_t j = 0; j < n; ++j) vel[0] += power_abs(v[j] - v_des, p);
  }
  terms.vel = vel[0] + vel[1];
  if (n < 2) {
    terms.lat_acc = terms.lon_acc = 0.0;
    return;
  }
  // Trapezoid: the end points count half.
  const double lat0 = kappa[0] * v[0] * v[0];
  const double lat1 = kappa[n - 1] * v[n - 1] * v[n - 1];
  terms.lat_acc = dt * ((lat[0] + lat[1]) - 0.5 * (lat0 * lat0 + lat1 * lat1));
  terms.lon_acc = dt * ((lon[0] + lon[1]) - 0.5 * (a[0] * a[0] + a[n - 1] * a[n - 1]));
}

}  // namespace rtplan
