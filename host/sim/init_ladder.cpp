#include "sim/init_ladder.hpp"

#include <algorithm>

namespace rtplan::sim {

PlanStatus init_with_ladder(Planner& planner, PlannerConfig& cfg, std::span<const Point2> reference,
                            std::span<const Point2> left, std::span<const Point2> right, double min_tube) {
  const double base_smoothing = cfg.reference.smoothing_length;
  PlanStatus st = PlanStatus::InvalidConfig;
  for (int attempt = 0; attempt < 24; ++attempt) {
    st = planner.init(cfg, reference, left, right);
    ReferenceConfig& r = cfg.reference;
    if (st == PlanStatus::PathCurvatureTooHigh && r.smoothing_length < 16.0) {
      r.smoothing_length *= 2.0;
    } else if (st == PlanStatus::PathCurvatureTooHigh && r.keep_curves && r.kappa_max < 0.3) {
      r.kappa_max = r.kappa_max < 0.19 ? 0.19 : 0.3;
      r.projection_width = std::min(r.projection_width, r.kappa_max < 0.3 ? 5.0 : 3.0);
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
