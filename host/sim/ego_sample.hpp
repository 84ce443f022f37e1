#pragma once
/// One driven ego state of the closed loop.

namespace rtplan::sim {

/// One driven ego state at the vehicle centre.
struct EgoSample {
  double t = 0.0, x = 0.0, y = 0.0, theta = 0.0, v = 0.0, a = 0.0, kappa = 0.0;
};

}  // namespace rtplan::sim
