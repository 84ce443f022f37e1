#include "rtplan/default_scene.hpp"

#include <array>
#include <cmath>

#include "rtplan/portable_math.hpp"
#include "rtplan/primary_resample.hpp"

namespace rtplan {
namespace {

constexpr double kStraightIn = 40.0;
constexpr double kRadius = 60.0;
constexpr double kArcLength = kRadius * pm::kHalfPi;
constexpr double kStraightOut = 60.0;
constexpr double kLength = kStraightIn + kArcLength + kStraightOut;
constexpr std::size_t kCount = 196;  // about 1 m apart

std::array<Point2, kCount> build(double d) {
  std::array<Point2, kCount> pts{};
  for (std::size_t i = 0; i < kCount; ++i) {
    const Pose p = default_road_pose(kLength * static_cast<double>(i) / static_cast<double>(kCount - 1), d);
    pts[i] = {p.x, p.y};
  }
  return pts;
}

Obstacle car(std::int32_t id, double s0, double d, double speed, std::size_t steps, double dt) {
  Obstacle o;
  o.id = id;
  o.shape.length = 4.6;
  o.shape.width = 1.9;
  for (std::size_t i = 0; i <= steps && i < kMaxPoints; ++i)
    o.prediction.push_back(default_road_pose(s0 + speed * dt * static_cast<double>(i), d));
  o.current = o.prediction[0];
  o.speed = speed;
  return o;
}

}  // namespace

Pose default_road_pose(double s, double d) {
  if (s <= kStraightIn) return {s, d, 0.0};
  if (s <= kStraightIn + kArcLength) {
    const double phi = (s - kStraightIn) / kRadius;
    const double r = kRadius - d;
    return {kStraightIn + r * pm::sin(phi), kRadius - r * pm::cos(phi), phi};
  }
  return {kStraightIn + kRadius - d, kRadius + (s - kStraightIn - kArcLength), pm::kHalfPi};
}

std::span<const Point2> default_reference_path() {
  static const std::array<Point2, kCount> points = build(0.0);
  return points;
}

std::span<const Point2> default_left_boundary() {
  static const std::array<Point2, kCount> points = build(kDefaultRoadHalfWidth);
  return points;
}

std::span<const Point2> default_right_boundary() {
  static const std::array<Point2, kCount> points = build(-kDefaultRoadHalfWidth);
  return points;
}

PlannerInput default_planner_input() {
  PlannerInput in;
  in.ego = {30.0, 0.8, 0.0, 12.0, 0.5, 0.0};
  in.desired_speed = 13.89;
  return in;
}

std::span<const Obstacle> default_obstacles(std::size_t steps, double dt) {
  static std::array<Obstacle, 2> obstacles{};
  obstacles[0] = car(1, 58.0, -2.2, 0.0, steps, dt);  // parked on the right edge, in the curve
  obstacles[1] = car(2, 52.0, 1.9, 7.0, steps, dt);   // a slower car ahead on the left
  return obstacles;
}

std::size_t spread_obstacles(std::size_t k, std::size_t steps, double dt, std::span<Obstacle> out) {
  std::size_t n = 0;
  for (; n < k && n < out.size(); ++n) {
    // Every 9 m from 45 m on, alternating sides, moving at 0 to 9 m/s.
    const double s0 = 45.0 + 9.0 * static_cast<double>(n);
    const double d = n % 2 == 0 ? -2.6 : 2.6;
    out[n] = car(static_cast<std::int32_t>(n + 1), s0, d, static_cast<double>(n % 4) * 3.0, steps, dt);
  }
  return n;
}

void spread_like_a_primary(std::span<const TrajectoryPoint> t, std::span<TrajectoryPoint> out) {
  const std::size_t n = out.size();
  if (t.size() < 2 || n < 2) return;
  const double span = t[t.size() - 1].t;
  std::size_t seg = 0;
  for (std::size_t j = 0; j < n; ++j) {
    // Dense near the start, wider later, as distance spacing is when the car accelerates.
    const double u = static_cast<double>(j) / static_cast<double>(n - 1);
    const double time = span * u * std::sqrt(u);
    while (seg + 2 < t.size() && t[seg + 1].t < time) ++seg;
    out[j] = interpolate(t[seg], t[seg + 1], time);
  }
}

}  // namespace rtplan
