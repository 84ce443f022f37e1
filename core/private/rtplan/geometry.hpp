#pragma once
/// Exact 2-D tests on convex shapes for the collision checks: separating-axis test of
/// convex polygons, circle and capsule (swept circle) against a polygon. Touching counts
/// as intersecting; a gap of any positive size does not.
#include <cstddef>

#include "rtplan/fixed_vector.hpp"
#include "rtplan/oriented_box.hpp"
#include "rtplan/reference_path.hpp"

namespace rtplan {

/// Most vertices of a convex polygon the checks handle (an obstacle polygon swept
/// between two steps, or an oriented box).
inline constexpr std::size_t kMaxConvexVertices = 16;

/// A convex polygon, vertices in counter-clockwise or clockwise order [m].
using ConvexPolygon = FixedVector<Point2, kMaxConvexVertices>;

/// The four corners of `box`, counter-clockwise.
void box_corners(const OrientedBox& box, Point2 out[4]);
/// The box aligned with the unit axis (ux, uy) enclosing `points` [m].
OrientedBox enclosing_box(const Point2* points, std::size_t count, double ux, double uy);
/// True if the convex polygons a and b (n and m vertices) share a point.
bool polygons_intersect(const Point2* a, std::size_t n, const Point2* b, std::size_t m);
/// True if the boxes share a point.
bool boxes_intersect(const OrientedBox& a, const OrientedBox& b);
/// Distance from point p to the convex polygon (0 inside) [m].
double point_polygon_distance(Point2 p, const Point2* poly, std::size_t n);
/// True if the capsule of radius r around segment p0-p1 meets the convex polygon.
bool capsule_intersects_polygon(Point2 p0, Point2 p1, double r, const Point2* poly, std::size_t n);

}  // namespace rtplan
