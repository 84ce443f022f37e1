#include "rtplan/longitudinal_profiles.hpp"

#include "rtplan/cost.hpp"
#include "rtplan/polynomial.hpp"

namespace rtplan {

void LongitudinalProfiles::build(const FrenetState& start, const SampleSet& samples,
                                 const ReferencePath& path, std::size_t n, double dt) {
  points = n;
  for (std::size_t i = 0; i < n; ++i) time[i] = static_cast<double>(i) * dt;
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
}

void LongitudinalProfiles::sample_path(std::size_t p, const ReferencePath& path) {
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
  double theta_prev = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const RefPoint r = path.eval_frame(s[p][i]);
    ref_dtheta[p][i] = i == 0 ? 0.0 : r.theta - theta_prev;
    theta_prev = r.theta;
    ref_cos[p][i] = r.cos_theta;
    ref_sin[p][i] = r.sin_theta;
    ref_kappa[p][i] = r.kappa;
    ref_dkappa[p][i] = r.dkappa;
  }
}

}  // namespace rtplan
