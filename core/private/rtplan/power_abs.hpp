#pragma once
/// |e|^p for an integer p >= 1 by repeated multiplication (the same bits on every target),
/// shared by J_vel and its lower bound.
#include <cmath>

namespace rtplan {

inline double power_abs(double e, int p) {
  const double ae = std::fabs(e);
  double term = ae;
  for (int k = 1; k < p; ++k) term *= ae;
  return term;
}

}  // namespace rtplan
