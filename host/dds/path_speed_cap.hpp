#pragma once
/// The speed cap of an Autoware Path: its points carry the velocities the behaviour planner
/// allows (0 at a stop line), which cap the planner's desired speed.
#include <span>

#include "rtplan/reference_path.hpp"

namespace rtplan::dds {

/// The speed the path allows a car at `ego` [m/s]: its velocity where the car is (on the
/// nearest segment, interpolated), and no more than the car can brake from at `decel`
/// [m/s^2] > 0 to every later point's velocity, sqrt(v_i^2 + 2 decel (s_i - s)), so a stop
/// ahead is slowed for in time. No speeds (or fewer than 2 points): infinity, no cap.
double path_speed_cap(std::span<const Point2> centre, std::span<const double> speeds, Point2 ego, double decel);

}  // namespace rtplan::dds
