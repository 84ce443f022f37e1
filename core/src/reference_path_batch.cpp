// ReferencePath's evaluation of many arc lengths at once (a profile's points): the same
// arithmetic as eval_frame and eval per point, bit for bit, as loops that vectorise. The
// segment index is clamped before it is converted (NaN and the ends give a valid index);
// the points beyond the ends (and NaN) are then evaluated one by one by eval_at.
#include <cstdint>

#include "rtplan/dispatch.hpp"
#include "rtplan/vector_count.hpp"
#include "rtplan/reference_path.hpp"

namespace rtplan {
namespace {

/// Gauss-Legendre nodes and weights on [0, 1] (eval_segment's).
constexpr double kNode[3] = {0.11270166537925831, 0.5, 0.88729833462074169};
constexpr double kWeight[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

/// The segment of arc length s: x = s / ds clamped to [0, top] (NaN: 0) before it is
/// converted, the segment eval_at finds for s inside the path. Inline in the kernels.
inline std::int32_t segment_index(double s, double inv_ds, double top) {
  const double x = s * inv_ds;
  const double above = x > 0.0 ? x : 0.0;  // two selects, no branch: the loops vectorise
  return static_cast<std::int32_t>(above < top ? above : top);
}

RTPLAN_KERNEL void frames_kernel(const double* __restrict s, std::size_t n, double inv_ds, double ds, double top,
                                 const double* __restrict node_theta, const double* __restrict node_cos,
                                 const double* __restrict node_sin, const double* __restrict node_kappa,
                                 const double* __restrict node_dkappa, double* __restrict theta,
                                 double* __restrict cos_t, double* __restrict sin_t, double* __restrict kappa,
                                 double* __restrict dkappa) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t k = segment_index(s[i], inv_ds, top);
    const double u = s[i] - static_cast<double>(k) * ds;
    const double alpha = u * (node_kappa[k] + 0.5 * node_dkappa[k] * u);
    double c = 0.0, sn = 0.0;
    ReferencePath::rotation_series(alpha, c, sn);
    theta[i] = node_theta[k] + alpha;
    cos_t[i] = node_cos[k] * c - node_sin[k] * sn;
    sin_t[i] = node_sin[k] * c + node_cos[k] * sn;
    kappa[i] = node_kappa[k] + node_dkappa[k] * u;
    dkappa[i] = node_dkappa[k];
  }
}

/// eval_positions' loop (restrict parameters, so it vectorises; gathers on AVX2).
RTPLAN_KERNEL void positions_kernel(const double* __restrict s, std::size_t n, double inv_ds, double ds, double top,
                                    const double* __restrict node_x, const double* __restrict node_y,
                                    const double* __restrict node_cos, const double* __restrict node_sin,
                                    const double* __restrict node_kappa, const double* __restrict node_dkappa,
                                    double* __restrict x, double* __restrict y) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t k = segment_index(s[i], inv_ds, top);
    const double u = s[i] - static_cast<double>(k) * ds;
    const double k0 = node_kappa[k];
    const double half_dk = 0.5 * node_dkappa[k];
    double ix = 0.0, iy = 0.0;
    for (int j = 0; j < 3; ++j) {
      const double w = kNode[j] * u;
      double c = 0.0, sn = 0.0;
      ReferencePath::rotation_series(w * (k0 + half_dk * w), c, sn);
      ix += kWeight[j] * c;
      iy += kWeight[j] * sn;
    }
    ix *= u;
    iy *= u;
    x[i] = node_x[k] + node_cos[k] * ix - node_sin[k] * iy;
    y[i] = node_y[k] + node_sin[k] * ix + node_cos[k] * iy;
  }
}

}  // namespace

void ReferencePath::eval_frames(const double* s, std::size_t n, ProfileFrames& out, std::size_t room) const {
  frames_kernel(s, vector_count(n, 0, room), inv_ds_, ds_, static_cast<double>(count_ - 2), theta_, cos_, sin_,
                kappa_, dkappa_, out.theta, out.cos_theta, out.sin_theta, out.kappa, out.dkappa);
  double* theta = out.theta;
  double* cos_t = out.cos_theta;
  double* sin_t = out.sin_theta;
  double* kappa = out.kappa;
  double* dkappa = out.dkappa;
  for (std::size_t i = 0; i < n; ++i) {
    if (s[i] > 0.0 && s[i] < length_) continue;
    const RefPoint r = eval_at(s[i], false);
    theta[i] = r.theta;
    cos_t[i] = r.cos_theta;
    sin_t[i] = r.sin_theta;
    kappa[i] = r.kappa;
    dkappa[i] = r.dkappa;
  }
}

void ReferencePath::eval_positions(const double* s, std::size_t n, double* x, double* y, std::size_t room) const {
  positions_kernel(s, vector_count(n, 0, room), inv_ds_, ds_, static_cast<double>(count_ - 2), x_, y_, cos_, sin_,
                   kappa_, dkappa_, x, y);
  for (std::size_t i = 0; i < n; ++i) {
    if (s[i] > 0.0 && s[i] < length_) continue;
    const RefPoint r = eval_at(s[i], true);
    x[i] = r.x;
    y[i] = r.y;
  }
}

}  // namespace rtplan
