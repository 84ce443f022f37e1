#pragma once
/// Plane geometry on polylines for the route: lengths, foot points, sub-polylines.
#include <vector>

#include "commonroad/scenario.hpp"

namespace rtplan::commonroad {

/// Length of the polyline [m].
double polyline_length(const std::vector<Point2>& pts);
/// Distance from p to the segment a-b [m].
double segment_distance(Point2 p, Point2 a, Point2 b);
/// Distance from p to the polyline pts [m].
double polyline_distance(Point2 p, const std::vector<Point2>& pts);
/// True if p lies inside the polygon (even-odd rule; any simple polygon).
bool point_in_polygon(Point2 p, const std::vector<Point2>& poly);
/// Arc length of the foot point of p on the polyline (its nearest segment) [m].
double arc_of(const std::vector<Point2>& pts, Point2 p);
/// Arc length of the foot of p on the first pass of the polyline near it: the first segment
/// whose distance from p is within `slack` of the nearest segment's [m] (a polyline that
/// passes p twice, arc_of takes the nearer pass).
double first_pass_arc(const std::vector<Point2>& pts, Point2 p, double slack);
/// The point at arc length s, clamped to the polyline's ends.
Point2 point_at(const std::vector<Point2>& pts, double s);
/// Appends p unless it lies within 5 cm of out's last point.
void append_point(std::vector<Point2>& out, Point2 p);
/// The part between arc lengths s0 < s1, its ends interpolated, appended to out (a point
/// within 5 cm of out's last one is left out).
void append_between(std::vector<Point2>& out, const std::vector<Point2>& pts, double s0, double s1);
/// The polyline with its ends and every point that lies farther than `tolerance` [m] from
/// the segment between the points kept around it (Douglas-Peucker): no point of `pts` is
/// farther than `tolerance` from the result.
std::vector<Point2> simplified(const std::vector<Point2>& pts, double tolerance);

}  // namespace rtplan::commonroad
