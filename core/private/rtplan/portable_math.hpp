#pragma once
/// One portable implementation of sin, cos and atan2 built from + - * / and sqrt only, so
/// that x86-64 and Arm builds give bit-identical results (glibc and picolibc differ by up
/// to 1 ulp). Accuracy: within about 1 ulp on the ranges the planner uses (|x| < 1e6).

namespace rtplan::pm {

inline constexpr double kPi = 3.141592653589793;
inline constexpr double kHalfPi = 1.5707963267948966;
inline constexpr double kTwoPi = 6.283185307179586;

}  // namespace rtplan::pm

namespace rtplan {

/// +infinity and a quiet NaN as doubles (INFINITY and NAN are floats in some C libraries).
inline constexpr double kInfinity = __builtin_inf();
inline constexpr double kNaN = __builtin_nan("");

}  // namespace rtplan

namespace rtplan::pm {

/// sin(x) [x in rad].
double sin(double x);
/// cos(x) [x in rad].
double cos(double x);
/// atan2(y, x) in (-pi, pi] [rad].
double atan2(double y, double x);
/// Angle wrapped to (-pi, pi] [rad].
double wrap_angle(double a);

}  // namespace rtplan::pm
