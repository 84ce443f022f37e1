#include "rtplan/candidate.hpp"

#include "rtplan/frenet.hpp"
#include "rtplan/portable_math.hpp"
#include "rtplan/dispatch.hpp"
#include "rtplan/vector_count.hpp"

namespace rtplan {

namespace {

/// compute_kinematics' loop over raw arrays: restrict parameters, so it vectorises without
/// run-time alias checks (GCC honours restrict parameters, not restrict locals, there).
RTPLAN_KERNEL void kinematics_kernel(std::size_t n, const double* __restrict sd, const double* __restrict sdd,
                                     const double* __restrict isd, const double* __restrict rc,
                                     const double* __restrict rs, const double* __restrict rk,
                                     const double* __restrict rdk, const double* __restrict d,
                                     const double* __restrict dd, const double* __restrict ddd,
                                     double* __restrict q, double* __restrict dp, double* __restrict v,
                                     double* __restrict a, double* __restrict kappa) {
  for (std::size_t i = 0; i < n; ++i) {
    const RefPoint r{0.0, 0.0, 0.0, rc[i], rs[i], rk[i], rdk[i]};
    const FrenetKinematics k = frenet_kinematics(r, sd[i], sdd[i], isd[i], d[i], dd[i], ddd[i]);
    q[i] = k.q;
    dp[i] = k.dp;
    v[i] = k.v;
    a[i] = k.a;
    kappa[i] = k.kappa;
  }
}

}  // namespace

void compute_kinematics(const LongitudinalProfiles& lon, std::size_t p, const LateralProfiles& lat, std::size_t q,
                        CandidateKinematics& out) {
  kinematics_kernel(vector_count(lon.points), lon.s_dot[p], lon.s_ddot[p], lon.inv_s_dot[p], lon.ref_cos[p],
                    lon.ref_sin[p], lon.ref_kappa[p], lon.ref_dkappa[p], lat.d[q], lat.d_dot[q], lat.d_ddot[q], out.q,
                    out.dp, out.v, out.a, out.kappa);
}

RTPLAN_KERNEL void compute_kinematics(const LongitudinalProfiles& lon, std::size_t p, const ArcLengthLateral& lat,
                        CandidateKinematics& out) {
  for (std::size_t i = 0; i < lon.points; ++i) {
    const RefPoint r{0.0, 0.0, 0.0, lon.ref_cos[p][i], lon.ref_sin[p][i], lon.ref_kappa[p][i], lon.ref_dkappa[p][i]};
    const FrenetKinematics k =
        frenet_kinematics_s(r, lon.s_dot[p][i], lon.s_ddot[p][i], lat.d[i], lat.d_prime[i], lat.d_pprime[i]);
    out.q[i] = k.q;
    out.dp[i] = k.dp;
    out.v[i] = k.v;
    out.a[i] = k.a;
    out.kappa[i] = k.kappa;
  }
}

namespace {

/// The cost terms given the lateral profile's offsets and its precomputed terms.
CostTerms cost_terms(const LongitudinalProfiles& lon, std::size_t p, const double* d, double ref_cost,
                     double lat_jerk_cost, const CandidateKinematics& k, const CostContext& ctx,
                     const CostConfig& config) {
  CostTerms t;
  const std::size_t n = lon.points;
  t.ref = ref_cost;
  t.lon_jerk = lon.jerk_cost[p];
  t.lat_jerk = lat_jerk_cost;
  t.target = lon.target_cost[p];
  kinematic_costs(k.v, k.a, k.kappa, n, ctx.dt, ctx.v_des, static_cast<int>(config.velocity_exponent), t);
  if (ctx.obstacles != nullptr && config.w_prox > 0.0)
    t.prox = ctx.prox_chunks != nullptr
                 ? proximity_cost(lon.s[p], d, n, *ctx.obstacles, ctx.ego_half_length, ctx.ego_half_width,
                                  config.prox_distance, ctx.prox_chunks->near[p])
                 : proximity_cost(lon.s[p], d, n, *ctx.obstacles, ctx.ego_half_length, ctx.ego_half_width,
                                  config.prox_distance);
  if (ctx.goal != nullptr && ctx.goal->active) {
    t.goal = goal_miss(lon.s[p], d, k.v, lon.ref_cos[p], lon.ref_sin[p], k.q, k.dp, *ctx.goal);
    t.goal_missed = t.goal > 0.0 ? 1 : 0;
  } else if (ctx.goal != nullptr && ctx.goal->hold) {
    t.goal_hold = static_cast<float>(goal_miss(lon.s[p], d, k.v, lon.ref_cos[p], lon.ref_sin[p], k.q, k.dp, *ctx.goal));
  }
  if (ctx.goal != nullptr) t.goal_left = goal_left(lon.s[p], d, *ctx.goal) ? 1 : 0;
  t.total = weighted_total(t, config);
  return t;
}

/// Trajectory point i from the path point r, the offset d and the kinematics k.
TrajectoryPoint trajectory_point(const RefPoint& r, const LongitudinalProfiles& lon, std::size_t p, std::size_t i,
                                 double d, const FrenetKinematics& k, double dt) {
  TrajectoryPoint tp;
  tp.t = static_cast<double>(i) * dt;
  tp.x = r.x - d * r.sin_theta;
  tp.y = r.y + d * r.cos_theta;
  tp.theta = frenet_heading(r, k);
  tp.v = k.v;
  tp.a = k.a;
  tp.kappa = k.kappa;
  tp.s = lon.s[p][i];
  tp.d = d;
  return tp;
}

}  // namespace

CostTerms candidate_cost(const LongitudinalProfiles& lon, std::size_t p, const LateralProfiles& lat,
                         std::size_t q, const CandidateKinematics& k, const CostContext& ctx,
                         const CostConfig& config) {
  return cost_terms(lon, p, lat.d[q], lat.ref_cost[q], lat.jerk_cost[q], k, ctx, config);
}

CostTerms candidate_cost(const LongitudinalProfiles& lon, std::size_t p, const ArcLengthLateral& lat,
                         const CandidateKinematics& k, const CostContext& ctx, const CostConfig& config) {
  return cost_terms(lon, p, lat.d, lat.ref_cost, lat.jerk_cost, k, ctx, config);
}

void write_trajectory(const ReferencePath& path, const LongitudinalProfiles& lon, std::size_t p,
                      const LateralProfiles& lat, std::size_t q, double dt, Trajectory& out) {
  out.clear();
  for (std::size_t i = 0; i < lon.points; ++i) {
    const RefPoint r = path.eval(lon.s[p][i]);
    const double d = lat.d[q][i];
    const FrenetKinematics k = frenet_kinematics(r, lon.s_dot[p][i], lon.s_ddot[p][i], lon.inv_s_dot[p][i], d,
                                                 lat.d_dot[q][i], lat.d_ddot[q][i]);
    out.push_back(trajectory_point(r, lon, p, i, d, k, dt));
  }
}

void write_trajectory(const ReferencePath& path, const LongitudinalProfiles& lon, std::size_t p,
                      const ArcLengthLateral& lat, double dt, Trajectory& out) {
  out.clear();
  for (std::size_t i = 0; i < lon.points; ++i) {
    const RefPoint r = path.eval(lon.s[p][i]);
    const FrenetKinematics k =
        frenet_kinematics_s(r, lon.s_dot[p][i], lon.s_ddot[p][i], lat.d[i], lat.d_prime[i], lat.d_pprime[i]);
    out.push_back(trajectory_point(r, lon, p, i, lat.d[i], k, dt));
  }
}

}  // namespace rtplan
