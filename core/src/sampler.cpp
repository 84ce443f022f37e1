#include "rtplan/sampler.hpp"

#include <cmath>

namespace rtplan {
namespace {

template <std::size_t N>
void linspace(double lo, double hi, std::uint32_t count, FixedVector<double, N>& out) {
  out.clear();
  if (count == 1) {
    out.push_back(0.5 * (lo + hi));
    return;
  }
  const double step = (hi - lo) / static_cast<double>(count - 1);
  for (std::uint32_t i = 0; i < count; ++i)
    out.push_back(i + 1 == count ? hi : lo + step * static_cast<double>(i));
}

/// Values within this of each other are one sample [m, m/s]: a rounding difference (a map
/// 5 km away gives d_now = -1e-13 for 0) must not change the sample set. A target within it
/// of the state's own sample adds none of its own, and of two samples whose distances to a
/// value differ by less, the first is the nearest (a lane-centre target of -1e-15 or +1e-13
/// between the samples -1 and +1 had replaced one or the other, and the drive differed).
constexpr double kSameSample = 1e-6;

/// Replaces the sample nearest to `value` (other than index `keep`; the first of near ties) by
/// `value`; returns its index.
template <std::size_t N>
std::size_t include_value(double value, FixedVector<double, N>& samples, std::size_t keep = static_cast<std::size_t>(-1)) {
  std::size_t nearest = keep == 0 ? 1 : 0;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (i != keep && std::fabs(samples[i] - value) < std::fabs(samples[nearest] - value) - kSameSample) nearest = i;
  samples[nearest] = value;
  return nearest;
}

}  // namespace

void make_samples(const SamplingConfig& c, double d_now, double v_now, double v_cap, SampleSet& out,
                  double d_target, double v_target) {
  linspace(c.t_min, c.t_max, c.t_count, out.t);
  linspace(c.d_min, c.d_max, c.d_count, out.d);
  linspace(c.v_min, c.v_max, c.v_count, out.v);
  const std::size_t kept = include_value(d_now, out.d);
  if (out.d.size() >= 2 && std::fabs(d_target - d_now) > kSameSample) include_value(d_target, out.d, kept);
  const double v_kept = std::fmin(std::fmax(v_now, 0.0), v_cap);
  const std::size_t kept_v = include_value(v_kept, out.v);
  // The desired speed as an end velocity, so a free road converges to it exactly instead
  // of hovering between two coarse samples.
  if (out.v.size() >= 2 && v_target >= 0.0 && std::fabs(v_target - v_kept) > kSameSample)
    include_value(std::fmin(v_target, v_cap), out.v, kept_v);
}

void refine_lateral_samples(const SamplingConfig& c, double d_now, SampleSet& out) {
  const double lo = std::fmax(std::fmin(c.d_min, d_now), d_now - c.refine_width);
  const double hi = std::fmin(std::fmax(c.d_max, d_now), d_now + c.refine_width);
  linspace(lo, hi, c.d_count, out.d);
  include_value(d_now, out.d);
}

void refine_speed_samples(const SamplingConfig& c, double v_now, double v_cap, SampleSet& out) {
  const double v = std::fmin(std::fmax(v_now, 0.0), v_cap);
  linspace(std::fmax(0.0, v - c.refine_speed), std::fmin(v_cap, v + c.refine_speed), c.v_count, out.v);
  include_value(v, out.v);
}

}  // namespace rtplan
