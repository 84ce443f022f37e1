#pragma once
/// An oriented box: the shape the collision checks keep per obstacle and step.

namespace rtplan {

/// An oriented box: centre, unit axis and half extents along and across it [m].
struct OrientedBox {
  double cx = 0.0;   ///< centre x [m]
  double cy = 0.0;   ///< centre y [m]
  double ux = 1.0;   ///< unit axis x [-]
  double uy = 0.0;   ///< unit axis y [-]
  double half_length = 0.0;  ///< along the axis [m]
  double half_width = 0.0;   ///< across the axis [m]
};

}  // namespace rtplan
