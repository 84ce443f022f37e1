#include "rtplan/default_scene.hpp"

#include <array>

#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

constexpr double kStraightIn = 40.0;
constexpr double kRadius = 60.0;
constexpr double kStraightOut = 60.0;
constexpr std::size_t kArcPoints = 95;  // about 1 m apart over the 94.2 m arc
constexpr std::size_t kCount = 40 + kArcPoints + 60 + 1;

std::array<Point2, kCount> build() {
  std::array<Point2, kCount> pts{};
  std::size_t n = 0;
  for (int i = 0; i < 40; ++i) pts[n++] = {static_cast<double>(i), 0.0};
  for (std::size_t i = 0; i < kArcPoints; ++i) {
    const double phi = pm::kHalfPi * static_cast<double>(i) / static_cast<double>(kArcPoints);
    pts[n++] = {kStraightIn + kRadius * pm::sin(phi), kRadius - kRadius * pm::cos(phi)};
  }
  for (int i = 0; i <= 60; ++i) pts[n++] = {kStraightIn + kRadius, kRadius + static_cast<double>(i) * (kStraightOut / 60.0)};
  return pts;
}

}  // namespace

std::span<const Point2> default_reference_path() {
  static const std::array<Point2, kCount> points = build();
  return points;
}

PlannerInput default_planner_input() {
  PlannerInput in;
  in.ego = {30.0, 0.8, 0.0, 12.0, 0.5, 0.0};
  in.desired_speed = 13.89;
  return in;
}

}  // namespace rtplan
