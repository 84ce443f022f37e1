#include "rtplan/road_stretches.hpp"

#include <cmath>

#include "rtplan/dispatch.hpp"
#include "rtplan/vector_count.hpp"

namespace rtplan {
namespace {

/// RoadStretches::contain's loop over raw arrays (restrict parameters, so it vectorises):
/// Road::stretch_contains per step, the same operations in the same order.
RTPLAN_KERNEL void contain_kernel(std::size_t n, const double* __restrict valid, const double* __restrict d_max,
                                  const double* __restrict kappa, const double* __restrict left,
                                  const double* __restrict right, const double* __restrict d,
                                  const double* __restrict rel_sin, const double* __restrict rel_cos, double hl,
                                  double hw, double r, double margin, double tol, double* __restrict sure) {
  for (std::size_t i = 0; i < n; ++i) {
    const double ad = std::fabs(d[i]);
    const double stretch = 1.0 - kappa[i] * (ad + r);
    const double offset = hl * std::fabs(rel_sin[i]) + hw * std::fabs(rel_cos[i]) + 0.5 * kappa[i] * r * r / stretch +
                          margin;
    const bool ok = (valid[i] > 0.0) & (ad <= d_max[i]) & (d[i] + offset - left[i] <= tol) &
                    (right[i] - (d[i] - offset) <= tol);
    sure[i] = ok ? 1.0 : 0.0;
  }
}

}  // namespace

void RoadStretches::reset(const double* d_max_per_step, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    d_max[i] = d_max_per_step[i];
    ready[i] = false;
  }
}

void RoadStretches::make(const Road& road, const double* s, std::size_t n, double half_length, double half_width) {
  road.make_stretches(s, n, half_length, half_width, *this);
}

void RoadStretches::contain(std::size_t n, const double* d, const double* rel_sin, const double* rel_cos,
                            double half_length, double half_width, double tolerance, double* sure) const {
  contain_kernel(vector_count(n), valid, d_max, kappa, left, right, d, rel_sin, rel_cos, half_length, half_width,
                 Road::quick_radius(half_length, half_width), kRoadQuickMargin, tolerance, sure);
}

}  // namespace rtplan
