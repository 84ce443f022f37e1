#include "sim/init_ladder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace rtplan::sim {

namespace {

/// The curvature bounds the ladder raises reference.kappa_max to, each with the widest
/// projection tube it allows (kappa_max * projection_width < 1 keeps the projection
/// unique; kappa_max * ds <= 0.2 bounds the highest at ds 0.5 m): a turn of 2.5 m radius
/// (a U-turn lanelet) is followed in a 2 m tube rather than cut by plain averaging.
struct CurvatureRung {
  double kappa_max;         ///< [1/m]
  double projection_width;  ///< [m]
};
constexpr CurvatureRung kCurvatureRungs[] = {{0.19, 5.0}, {0.3, 3.0}, {0.4, 2.0}};

/// How far the prepared reference may run from the route's centre line before a higher
/// curvature bound is tried instead of the smoothing [m]: smoothing a kink away costs
/// centimetres, smoothing a tight turn (16 m round a 6 m radius) cuts it by half a metre,
/// and a long car in a narrow turn lane then finds no candidate that fits the lane
/// (CHN_Sha-4_4, -4_7, DEU_Muc-11_1 stood at the turn's entry).
constexpr double kFollowTolerance = 0.25;
/// The narrowest projection tube the ladder goes to for following the centre line more
/// closely [m]: below it a lane change to the next lane is out of the tube, and a route's
/// own kinks (where its lanelets join) are not worth following at that cost (FRA_Anglet-2_1
/// followed one of 0.37 1/m at 8 m/s in a 2 m tube: no candidate was feasible).
constexpr double kFollowMinTube = 3.0;
/// Most smoothing the ladder gives a reference for its kinks before it raises the curvature
/// bound [m].
constexpr double kMaxKinkSmoothing = 16.0;
/// Spacing of the points of the centre line the deviation is measured at [m].
constexpr double kFollowStep = 1.0;

/// Largest distance from the points of `reference` (every kFollowStep along it) to the
/// reference `planner` prepared from them [m]; points beyond its ends count none.
double deviation(const Planner& planner, std::span<const Point2> reference) {
  const ReferencePath& path = planner.reference_path();
  double worst = 0.0;
  const auto measure = [&](Point2 p) {
    Projection pr;
    if (path.project(p.x, p.y, pr) == PlanStatus::Ok) worst = std::max(worst, std::fabs(pr.d));
  };
  for (std::size_t i = 0; i + 1 < reference.size(); ++i) {
    const Point2 a = reference[i], b = reference[i + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / kFollowStep)));
    for (int j = 0; j < pieces; ++j) {
      const double u = static_cast<double>(j) / pieces;
      measure({a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)});
    }
  }
  if (!reference.empty()) measure(reference.back());
  return worst;
}

/// Whether the footprint centred on `planner`'s reference, heading along it, lies on the
/// road at every sample: a reference that cuts a turn where the road is wide enough (a
/// junction's open corner) is faster to drive than the centre line and is kept; one that
/// cuts a turn lane's edge is not (no candidate that follows it fits the lane).
bool holds_footprint(const Planner& planner) {
  const ReferencePath& path = planner.reference_path();
  const Road& road = planner.road();
  if (!road.enabled()) return true;
  const double hl = planner.footprint().half_length, hw = planner.footprint().half_width;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double s = static_cast<double>(k) * path.ds();
    const RefPoint r = path.eval(s);
    const double tx = r.cos_theta, ty = r.sin_theta, nx = -r.sin_theta, ny = r.cos_theta;
    const Point2 corners[4] = {{r.x + hl * tx - hw * nx, r.y + hl * ty - hw * ny},
                               {r.x + hl * tx + hw * nx, r.y + hl * ty + hw * ny},
                               {r.x - hl * tx + hw * nx, r.y - hl * ty + hw * ny},
                               {r.x - hl * tx - hw * nx, r.y - hl * ty - hw * ny}};
    double left = 0.0, right = 0.0;
    if (road.side_excess(path, corners, 4, s, left, right) && (left > 0.0 || right > 0.0)) return false;
  }
  return true;
}

/// The first rung above `kappa_max`, or nullptr past the last.
const CurvatureRung* next_rung(double kappa_max) {
  for (const CurvatureRung& r : kCurvatureRungs)
    if (kappa_max < r.kappa_max) return &r;
  return nullptr;
}

/// `r` on `rung`: its curvature bound and tube, the configured smoothing again.
void climb(ReferenceConfig& r, const CurvatureRung& rung, double base_smoothing) {
  r.kappa_max = rung.kappa_max;
  r.projection_width = std::min(r.projection_width, rung.projection_width);
  r.smoothing_length = base_smoothing;
}

/// How far the reference `cfg` prepares runs from the centre line before it is fitted to
/// the road [m] (infinite if it prepares none); leaves `planner` on that unfitted reference.
double cut_by(Planner& planner, const PlannerConfig& cfg, std::span<const Point2> reference,
              std::span<const Point2> left, std::span<const Point2> right) {
  PlannerConfig unfitted = cfg;
  unfitted.reference.fit_road = false;
  if (planner.init(unfitted, reference, left, right) != PlanStatus::Ok) return std::numeric_limits<double>::infinity();
  return deviation(planner, reference);
}

}  // namespace

PlanStatus init_with_ladder(Planner& planner, PlannerConfig& cfg, std::span<const Point2> reference,
                            std::span<const Point2> left, std::span<const Point2> right, double min_tube) {
  const double base_smoothing = cfg.reference.smoothing_length;
  PlanStatus st = PlanStatus::InvalidConfig;
  // The configuration that prepared a reference smoothed beyond the base and cut the route
  // least, and by how much: while it cuts more than kFollowTolerance where the car does not
  // fit the road, the curvature rungs above it are tried, and it is taken back where none
  // prepares a closer reference or one the car fits.
  std::optional<std::pair<double, PlannerConfig>> cutting;
  for (int attempt = 0; attempt < 32; ++attempt) {
    st = planner.init(cfg, reference, left, right);
    ReferenceConfig& r = cfg.reference;
    const CurvatureRung* rung = next_rung(r.kappa_max);
    if (st == PlanStatus::Ok && r.smoothing_length > base_smoothing && r.keep_curves) {
      if (holds_footprint(planner)) return st;  // the car fits the road on it: kept as prepared
      const double cut = cut_by(planner, cfg, reference, left, right);
      if (!cutting || cut < cutting->first) cutting = std::make_pair(cut, cfg);
      if (cut > kFollowTolerance && rung != nullptr && rung->projection_width >= kFollowMinTube) {
        climb(r, *rung, base_smoothing);
        continue;
      }
    }
    const bool smoother_or_higher = st == PlanStatus::PathCurvatureTooHigh && (r.smoothing_length < kMaxKinkSmoothing || rung != nullptr);
    if (cutting && !smoother_or_higher) {
      // Followed closely enough, or the rungs above prepared nothing closer: the closest.
      if (st != PlanStatus::Ok || r.smoothing_length > base_smoothing) cfg = cutting->second;
      return planner.init(cfg, reference, left, right);
    }
    if (st == PlanStatus::PathCurvatureTooHigh && r.smoothing_length < kMaxKinkSmoothing) {
      r.smoothing_length *= 2.0;
    } else if (st == PlanStatus::PathCurvatureTooHigh && r.keep_curves && rung != nullptr) {
      climb(r, *rung, base_smoothing);
    } else if (st == PlanStatus::PathCurvatureTooHigh && r.keep_curves) {
      r.keep_curves = false;
      r.smoothing_length = 4.0;
    } else if (st == PlanStatus::PathCurvatureTooHigh && r.smoothing_length < 32.0) {
      r.smoothing_length *= 2.0;
    } else if (st == PlanStatus::PathSelfIntersecting && r.projection_width > min_tube) {
      r.projection_width -= 1.0;
    } else if (st == PlanStatus::PathCapacity && r.ds < 2.0 && r.kappa_max * r.ds * 2 <= 0.2) {
      r.ds *= 2.0;
    } else {
      break;
    }
  }
  return st;
}

}  // namespace rtplan::sim
