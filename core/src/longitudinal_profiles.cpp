#include "rtplan/longitudinal_profiles.hpp"

#include "rtplan/cost.hpp"
#include "rtplan/polynomial.hpp"

namespace rtplan {

void LongitudinalProfiles::build(const FrenetState& start, const SampleSet& samples,
                                 const ReferencePath& path, std::size_t n, double dt) {
  points = n;
  count = samples.t.size() * samples.v.size();
  std::size_t p = 0;
  double jerk[kMaxPoints];
  for (std::size_t it = 0; it < samples.t.size(); ++it) {
    for (std::size_t iv = 0; iv < samples.v.size(); ++iv, ++p) {
      const QuarticPolynomial poly = QuarticPolynomial::velocity_keeping(
          start.s, start.s_dot, start.s_ddot, samples.v[iv], samples.t[it]);
      for (std::size_t i = 0; i < n; ++i) {
        const Motion1d m = poly.at(static_cast<double>(i) * dt);
        s[p][i] = m.p;
        s_dot[p][i] = m.v;
        s_ddot[p][i] = m.a;
        jerk[i] = m.j * m.j;
      }
      jerk_cost[p] = trapezoid(jerk, n, dt);
      sample_path(p, path);
    }
  }
}

void LongitudinalProfiles::sample_path(std::size_t p, const ReferencePath& path) {
  reason[p] = RejectReason::None;
  fail_step[p] = 0;
  for (std::size_t i = 0; i < points; ++i) {
    const double sd = s_dot[p][i];
    inv_s_dot[p][i] = 1.0 / (sd > kMinSDot ? sd : kMinSDot);
    const RefPoint r = path.eval_frame(s[p][i]);
    ref_cos[p][i] = r.cos_theta;
    ref_sin[p][i] = r.sin_theta;
    ref_kappa[p][i] = r.kappa;
    ref_dkappa[p][i] = r.dkappa;
    if (reason[p] != RejectReason::None || i == 0) continue;
    // Reversing (s_dot < 0) or leaving the path ends rejects every candidate built on it.
    if (sd < -1e-9) {
      reason[p] = RejectReason::Velocity;
      fail_step[p] = static_cast<std::uint8_t>(i);
    } else if (s[p][i] > path.length() || s[p][i] < 0.0) {
      reason[p] = RejectReason::OutsidePath;
      fail_step[p] = static_cast<std::uint8_t>(i);
    }
  }
}

}  // namespace rtplan
