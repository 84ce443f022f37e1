#include "rtplan/portable_math.hpp"

#include <cmath>

namespace rtplan::pm {
namespace {

// Cody-Waite split of pi/2: kPio2Hi has 33 significant bits, so k * kPio2Hi is exact
// for |k| < 2^20 and the reduction keeps its precision.
constexpr double kPio2Hi = 1.57079632673412561417e+00;
constexpr double kPio2Mid = 6.07710050630396597660e-11;
constexpr double kPio2Lo = 2.02226624879595063154e-21;
constexpr double kTwoOverPi = 0.6366197723675814;

// Taylor kernels on |r| <= pi/4; truncation error below 1e-16 relative.
double sin_kernel(double r) {
  const double z = r * r;
  const double p =
      -1.0 / 6.0 +
      z * (1.0 / 120.0 +
           z * (-1.0 / 5040.0 +
                z * (1.0 / 362880.0 +
                     z * (-1.0 / 39916800.0 + z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0))))));
  return r + r * z * p;
}

double cos_kernel(double r) {
  const double z = r * r;
  const double p =
      1.0 / 24.0 +
      z * (-1.0 / 720.0 +
           z * (1.0 / 40320.0 +
                z * (-1.0 / 3628800.0 +
                     z * (1.0 / 479001600.0 + z * (-1.0 / 87178291200.0 + z * (1.0 / 20922789888000.0))))));
  return 1.0 - 0.5 * z + z * z * p;
}

// Reduces x to r in [-pi/4, pi/4] with x = r + q * pi/2; returns q mod 4.
int reduce(double x, double& r) {
  const double k = std::floor(x * kTwoOverPi + 0.5);
  r = ((x - k * kPio2Hi) - k * kPio2Mid) - k * kPio2Lo;
  const double q = k - 4.0 * std::floor(k * 0.25);
  return static_cast<int>(q);
}

// atan on [0, 1]: shift by the nearest of 0, 1/4, 1/2, 3/4, 1 so that the series
// argument stays below 0.13, where 10 terms reach double precision.
constexpr double kAtanCentre[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
constexpr double kAtanValue[5] = {0.0, 0.24497866312686414, 0.4636476090008061,
                                  0.6435011087932844, 0.7853981633974483};

double atan_series(double t) {
  const double z = t * t;
  double p = 1.0 / 21.0;
  for (int n = 9; n >= 0; --n) {
    p = 1.0 / static_cast<double>(2 * n + 1) - z * p;
  }
  return t * p;
}

double atan_unit(double t) {
  const int i = static_cast<int>(std::floor(t * 4.0 + 0.5));
  const double c = kAtanCentre[i];
  const double u = (t - c) / (1.0 + t * c);
  return kAtanValue[i] + atan_series(u);
}

}  // namespace

double sin(double x) {
  if (!std::isfinite(x)) return x - x;
  double r = 0.0;
  switch (reduce(x, r)) {
    case 0: return sin_kernel(r);
    case 1: return cos_kernel(r);
    case 2: return -sin_kernel(r);
    default: return -cos_kernel(r);
  }
}

double cos(double x) {
  if (!std::isfinite(x)) return x - x;
  double r = 0.0;
  switch (reduce(x, r)) {
    case 0: return cos_kernel(r);
    case 1: return -sin_kernel(r);
    case 2: return -cos_kernel(r);
    default: return sin_kernel(r);
  }
}

double atan2(double y, double x) {
  if (std::isnan(x) || std::isnan(y)) return x + y;
  const double ax = std::fabs(x);
  const double ay = std::fabs(y);
  double a = 0.0;
  if (ax == 0.0 && ay == 0.0) {
    a = 0.0;
  } else if (std::isinf(ax) && std::isinf(ay)) {
    a = 0.25 * kPi;
  } else if (ay <= ax) {
    a = atan_unit(ay / ax);
  } else {
    a = kHalfPi - atan_unit(ax / ay);
  }
  if (std::signbit(x)) a = kPi - a;
  return std::signbit(y) ? -a : a;
}

double wrap_angle(double a) {
  if (!std::isfinite(a)) return a - a;
  if (a > -kPi && a <= kPi) return a;
  const double k = std::floor((a + kPi) / kTwoPi);
  double w = (a - k * 6.28318530717958623200) - k * 2.44929359829470635445e-16;
  if (w <= -kPi) w += kTwoPi;
  if (w > kPi) w -= kTwoPi;
  return w;
}

}  // namespace rtplan::pm
