#pragma once
/// End-state samples: tau, lateral offset and end velocity. Uniform in each range; the
/// sample nearest to the current lateral offset (and speed) is replaced by the current
/// value, so that "keep doing what you do" is always a candidate and the count stays fixed.
#include "rtplan/capacity.hpp"
#include "rtplan/fixed_vector.hpp"
#include "rtplan/planner_config.hpp"

namespace rtplan {

/// The three sample lists of one cycle.
struct SampleSet {
  FixedVector<double, kMaxTimeSamples> t;      ///< end times tau [s]
  FixedVector<double, kMaxLateralSamples> d;   ///< lateral end offsets [m]
  FixedVector<double, kMaxVelocitySamples> v;  ///< end velocities [m/s]
};

/// Samples for a start at lateral offset d_now [m] and speed v_now [m/s]; v_now is
/// clamped to [0, v_cap] before it is included. With two or more lateral samples the
/// lateral target d_target [m] replaces the nearest of the others; likewise, with two or
/// more velocity samples, the desired speed v_target [m/s] (none when negative).
void make_samples(const SamplingConfig& config, double d_now, double v_now, double v_cap,
                  SampleSet& out, double d_target = 0.0, double v_target = -1.0);

/// The lateral samples of the refinement pass (SamplingConfig::refine_width): d_count
/// offsets spread over d_now +- refine_width, clipped to [min(d_min, d_now), max(d_max,
/// d_now)] (the grid's envelope, so no candidate reaches farther than the grid's), with
/// d_now itself among them. Leaves `out.t` and `out.v` as they are.
void refine_lateral_samples(const SamplingConfig& config, double d_now, SampleSet& out);

/// The end speeds of the speed refinement pass (SamplingConfig::refine_speed): v_count
/// speeds spread over v_now +- refine_speed, clipped to [0, v_cap], with v_now (clamped to
/// it) among them. Leaves `out.t` and `out.d` as they are.
void refine_speed_samples(const SamplingConfig& config, double v_now, double v_cap, SampleSet& out);

}  // namespace rtplan
