#include "rtplan/longitudinal_profiles.hpp"

#include "rtplan/portable_math.hpp"

#include "rtplan/cost.hpp"
#include "rtplan/polynomial.hpp"
#include "rtplan/dispatch.hpp"

#include <cmath>

namespace rtplan {
namespace {

/// The distinct steps in [1, n - 1] at the first, middle and last step of [t_lo, t_hi],
/// none before t_min; returns their number (0 when the window misses the horizon). A
/// quintic shorter than the shortest sampled end time is not allowed: the feasibility
/// check sees its acceleration only at the grid points, and one ending a step after the
/// start moves the car any distance with any speed it likes.
std::size_t target_steps(const LongitudinalTarget& target, std::size_t n, double dt, double t_min,
                         std::size_t (&steps)[kMaxTargetProfiles]) {
  if (n < 2) return 0;
  const double lo = std::fmax(1.0, std::ceil(std::fmax(target.t_lo, t_min) / dt - 1e-9));
  const double hi = std::fmin(static_cast<double>(n - 1), std::floor(target.t_hi / dt + 1e-9));
  if (!(lo <= hi)) return 0;
  const auto a = static_cast<std::size_t>(lo), b = static_cast<std::size_t>(hi);
  std::size_t count = 0;
  for (const std::size_t k : {a, (a + b) / 2, b})
    if (count == 0 || steps[count - 1] != k) steps[count++] = k;
  return count;
}

}  // namespace

void LongitudinalProfiles::set_time_grid(std::size_t n, double dt) {
  points = n;
  for (std::size_t i = 0; i < n; ++i) time[i] = static_cast<double>(i) * dt;
}

void LongitudinalProfiles::build(const FrenetState& start, const SampleSet& samples,
                                 const ReferencePath& path, std::size_t n, double dt,
                                 const std::optional<LongitudinalTarget>& target) {
  set_time_grid(n, dt);
  count = samples.t.size() * samples.v.size();
  std::size_t p = 0;
  double jerk[kMaxPoints];
  for (std::size_t it = 0; it < samples.t.size(); ++it) {
    for (std::size_t iv = 0; iv < samples.v.size(); ++iv, ++p) {
      const QuarticPolynomial poly = QuarticPolynomial::velocity_keeping(
          start.s, start.s_dot, start.s_ddot, samples.v[iv], samples.t[it]);
      poly.sample(time, n, s[p], s_dot[p], s_ddot[p], jerk);
      jerk_cost[p] = trapezoid(jerk, n, dt);
      sample_path(p, path);
    }
  }
  grid_count = count;
  std::size_t steps[kMaxTargetProfiles];
  double t_min = kInfinity;
  for (const double t : samples.t) t_min = std::fmin(t_min, t);
  const std::size_t k_count = target ? target_steps(*target, n, dt, samples.t.empty() ? 0.0 : t_min, steps) : 0;
  for (std::size_t k = 0; k < k_count; ++k, ++p) {
    target_tau[k] = static_cast<double>(steps[k]) * dt;
    const QuinticPolynomial poly =
        QuinticPolynomial::to_state(start.s, start.s_dot, start.s_ddot, target->s, target->v, target_tau[k]);
    poly.sample(time, n, s[p], s_dot[p], s_ddot[p], jerk);
    jerk_cost[p] = trapezoid(jerk, n, dt);
    sample_path(p, path);
  }
  count = p;
  // J_target of every profile: how far from the target it is at the best window step.
  for (std::size_t j = 0; j < count; ++j) {
    double best = k_count == 0 ? 0.0 : kInfinity;
    for (std::size_t k = 0; k < k_count; ++k) {
      const double e = s[j][steps[k]] - target->s;
      best = std::fmin(best, e * e);
    }
    target_cost[j] = best;
  }
}

RTPLAN_KERNEL void LongitudinalProfiles::sample_path(std::size_t p, const ReferencePath& path) {
  const std::size_t n = points;
  // Reversing (s_dot < 0) or leaving the path ends rejects every candidate built on it;
  // step 0 is the measured state and is not judged.
  reason[p] = RejectReason::None;
  fail_step[p] = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (s_dot[p][i] < -1e-9) {
      reason[p] = RejectReason::Velocity;
    } else if (!(s[p][i] >= 0.0 && s[p][i] <= path.length())) {
      reason[p] = RejectReason::OutsidePath;
    } else {
      continue;
    }
    fail_step[p] = static_cast<std::uint8_t>(i);
    break;
  }
  const double* __restrict sd = s_dot[p];
  double* __restrict inv = inv_s_dot[p];
  for (std::size_t i = 0; i < n; ++i) inv[i] = 1.0 / (sd[i] > kMinSDot ? sd[i] : kMinSDot);  // vectorises
  double theta[kMaxPoints];
  ProfileFrames frames{theta, ref_cos[p], ref_sin[p], ref_kappa[p], ref_dkappa[p]};
  path.eval_frames(s[p], n, frames, kMaxPoints);
  ref_dtheta[p][0] = 0.0;
  for (std::size_t i = 1; i < n; ++i) ref_dtheta[p][i] = theta[i] - theta[i - 1];
}

}  // namespace rtplan
