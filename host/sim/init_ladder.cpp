#include "sim/init_ladder.hpp"

#include <algorithm>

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

/// The first rung above `kappa_max`, or nullptr past the last.
const CurvatureRung* next_rung(double kappa_max) {
  for (const CurvatureRung& r : kCurvatureRungs)
    if (kappa_max < r.kappa_max) return &r;
  return nullptr;
}

}  // namespace

PlanStatus init_with_ladder(Planner& planner, PlannerConfig& cfg, std::span<const Point2> reference,
                            std::span<const Point2> left, std::span<const Point2> right, double min_tube) {
  const double base_smoothing = cfg.reference.smoothing_length;
  PlanStatus st = PlanStatus::InvalidConfig;
  for (int attempt = 0; attempt < 32; ++attempt) {
    st = planner.init(cfg, reference, left, right);
    ReferenceConfig& r = cfg.reference;
    const CurvatureRung* rung = next_rung(r.kappa_max);
    if (st == PlanStatus::PathCurvatureTooHigh && r.smoothing_length < 16.0) {
      r.smoothing_length *= 2.0;
    } else if (st == PlanStatus::PathCurvatureTooHigh && r.keep_curves && rung != nullptr) {
      r.kappa_max = rung->kappa_max;
      r.projection_width = std::min(r.projection_width, rung->projection_width);
      r.smoothing_length = base_smoothing;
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
