#pragma once
// Reference polylines for tests: analytic shapes sampled densely.
#include <cmath>
#include <vector>

#include "rtplan/reference_path.hpp"

namespace rtplan::test {

/// Arc of radius r [m] from angle 0 to `sweep` [rad], centre (0, r), starting at the origin heading +x.
inline std::vector<Point2> circle_path(double r, double sweep, double step = 0.5) {
  std::vector<Point2> pts;
  const int n = static_cast<int>(std::ceil(r * sweep / step));
  for (int i = 0; i <= n; ++i) {
    const double phi = sweep * i / n;
    pts.push_back({r * std::sin(phi), r - r * std::cos(phi)});
  }
  return pts;
}

/// y = amp sin(2 pi x / wavelength) for x in [0, length].
inline std::vector<Point2> sine_path(double amp, double wavelength, double length, double step = 0.25) {
  std::vector<Point2> pts;
  for (double x = 0.0; x <= length + 1e-9; x += step) pts.push_back({x, amp * std::sin(2.0 * M_PI * x / wavelength)});
  return pts;
}

/// Straight line along +x of the given length.
inline std::vector<Point2> straight_path(double length, double step = 1.0) {
  std::vector<Point2> pts;
  for (double x = 0.0; x <= length + 1e-9; x += step) pts.push_back({x, 0.0});
  return pts;
}

}  // namespace rtplan::test
