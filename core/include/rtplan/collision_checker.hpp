#pragma once
/// Collision and road checks of one candidate against the prepared obstacles. For every
/// step i the ego footprint swept over [t_{i-1}, t_i] (the box enclosing both footprints,
/// inflated by the rotation bulge and by the sagitta kappa ds^2 / 8 of the curved path
/// between the samples) is tested against the obstacle's swept shape of the same step:
/// a collision between two samples cannot be missed. Broad phase: bounding circles.
#include <cstddef>
#include <cstdint>
#include <limits>

#include "rtplan/arc_length_lateral.hpp"
#include "rtplan/capacity.hpp"
#include "rtplan/lateral_profiles.hpp"
#include "rtplan/longitudinal_profiles.hpp"
#include "rtplan/obstacle_set.hpp"
#include "rtplan/reject_reason.hpp"
#include "rtplan/road.hpp"
#include "rtplan/road_stretches.hpp"

namespace rtplan {

/// Cartesian geometry of one candidate: centre, heading unit vector, curvature, and the
/// centre's (s, d) on the path. The arrays start as zeros: the kernels may read on past
/// `points` to whole vectors (vector_count), and must find defined values there.
struct CandidateGeometry {
  std::size_t points = 0;
  double x[kMaxPoints] = {};      ///< [m]
  double y[kMaxPoints] = {};      ///< [m]
  double hx[kMaxPoints] = {};     ///< heading unit vector [-]
  double hy[kMaxPoints] = {};     ///< heading unit vector [-]
  double kappa[kMaxPoints] = {};  ///< [1/m]
  double s[kMaxPoints] = {};      ///< arc length of the centre on the path [m]
  double d[kMaxPoints] = {};      ///< lateral offset of the centre from the path [m]
  double rel_sin[kMaxPoints] = {};  ///< sin of the heading relative to the path's [-]
  double rel_cos[kMaxPoints] = {};  ///< cos of the heading relative to the path's [-]
};

/// The ego footprint and the tolerances of the checks.
struct FootprintSpec {
  double half_length = 0.0;     ///< [m]
  double half_width = 0.0;      ///< [m]
  double kappa_step = 0.0;      ///< largest curvature change between steps [1/m]
  double road_tolerance = 0.0;  ///< a corner may be this far beyond a road limit [m]
  /// The largest curvature the vehicle drives [1/m]: the curvature within a step is at most
  /// its ends' plus kappa_step, and never beyond this (a loose kappa_dot_max, 1000, made
  /// every swept box metres wide and every candidate collide).
  double kappa_max = std::numeric_limits<double>::infinity();
};

/// Verdict of the checks: None, Collision or OffRoad, with the step and obstacle index.
struct CollisionResult {
  RejectReason reason = RejectReason::None;  ///< None, Collision or OffRoad
  std::uint8_t step = 0;                     ///< first failing step
  std::int32_t obstacle = -1;                ///< index of the obstacle hit, -1 for none
  std::uint32_t narrow_tests = 0;            ///< exact shape tests run
  std::uint32_t road_projections = 0;        ///< footprints tested corner by corner (each corner by its own bound, else projected onto the path)
};

/// The path's positions at the arc lengths of one longitudinal profile: what every
/// candidate of that profile shares (the profile keeps the path's frame itself).
struct ProfilePositions {
  double x[kMaxPoints];  ///< [m]
  double y[kMaxPoints];  ///< [m]
};

/// The path's positions at the arc lengths of longitudinal profile p, into `out`.
void reference_positions(const ReferencePath& path, const LongitudinalProfiles& lon, std::size_t p,
                         ProfilePositions& out);
/// Fills `out` for (lon profile p) x (lat profile q); `refs` the path's positions at p's
/// arc lengths (reference_positions).
void candidate_geometry(const ProfilePositions& refs, const LongitudinalProfiles& lon, std::size_t p,
                        const LateralProfiles& lat, std::size_t q, CandidateGeometry& out);
/// The same for a lateral profile in arc length.
void candidate_geometry(const ProfilePositions& refs, const LongitudinalProfiles& lon, std::size_t p,
                        const ArcLengthLateral& lat, CandidateGeometry& out);

/// The four footprint corners at step i of `g`.
void footprint_corners(const CandidateGeometry& g, std::size_t i, const FootprintSpec& spec, Point2 out[4]);

/// Checks `g` against every obstacle of `obstacles` and against `road`; `stretches` holds
/// the road's look-ups of g's longitudinal profile (made here where missing).
CollisionResult check_collisions(const CandidateGeometry& g, ObstacleSet& obstacles, const Road& road,
                                 const ReferencePath& path, const FootprintSpec& spec, RoadStretches& stretches);

}  // namespace rtplan
