#include "rtplan/swept_footprints.hpp"

#include <cmath>

#include "rtplan/dispatch.hpp"
#include "rtplan/vector_count.hpp"

namespace rtplan {
namespace {

/// Steps [from, last), from >= 1, into the entries i - off: each step's box from its own
/// and the previous step's pose. In the frame of the heading u at t_i (normal n), the
/// footprint at t_{i-1} has its centre at (a, b) and its axis at angle phi (cos c = u'.u,
/// sin s = u' x u), so its corners reach a +- (hl |c| + hw |s|) along u and b +- (hl |s| + hw |c|) along n; the
/// box spans these and the footprint at t_i, [-hl, hl] x [-hw, hw].
RTPLAN_KERNEL void sweep_steps(std::size_t from, std::size_t last, std::size_t off, const double* __restrict x,
                               const double* __restrict y, const double* __restrict hx, const double* __restrict hy,
                               const double* __restrict kap, double hl, double hw, double kappa_step, double kappa_max, double radius,
                               double* __restrict ocx, double* __restrict ocy, double* __restrict ohl,
                               double* __restrict ohw, double* __restrict orr) {
  // Restrict parameters: no run-time alias checks per chunk, and the loop vectorises.
  for (std::size_t i = from; i < last; ++i) {
    const double ux = hx[i], uy = hy[i], px = hx[i - 1], py = hy[i - 1];
    const double dx = x[i - 1] - x[i], dy = y[i - 1] - y[i];
    const double a = dx * ux + dy * uy, b = dy * ux - dx * uy;
    const double c = px * ux + py * uy, s = px * uy - py * ux;
    const double ac = std::fabs(c), as = std::fabs(s);
    const double ea = hl * ac + hw * as, eb = hl * as + hw * ac;
    const double lo_u = a - ea < -hl ? a - ea : -hl, hi_u = a + ea > hl ? a + ea : hl;
    const double lo_n = b - eb < -hw ? b - eb : -hw, hi_n = b + eb > hw ? b + eb : hw;
    const double mu = 0.5 * (lo_u + hi_u), mn = 0.5 * (lo_n + hi_n);
    // A corner turning by dtheta bulges out of the hull of its end positions by at most
    // radius (1 - cos(dtheta / 2)); the path between the samples bends by its curvature.
    // c >= -1 but for rounding: |.| keeps the root real without a branch (a clamp becomes
    // one, and the loop would not vectorise).
    const double bulge = radius * (1.0 - std::sqrt(std::fabs(0.5 * (1.0 + c))));
    const double k0 = std::fabs(kap[i - 1]), k1 = std::fabs(kap[i]);
    const double k_step = (k0 > k1 ? k0 : k1) + kappa_step;
    const double kappa = k_step < kappa_max ? k_step : kappa_max;
    const double grow = bulge + kappa * (dx * dx + dy * dy) * 0.125;
    const double l = 0.5 * (hi_u - lo_u) + grow, w = 0.5 * (hi_n - lo_n) + grow;
    ocx[i - off] = x[i] + mu * ux - mn * uy;
    ocy[i - off] = y[i] + mu * uy + mn * ux;
    ohl[i - off] = l;
    ohw[i - off] = w;
    orr[i - off] = std::sqrt(l * l + w * w);
  }
}

}  // namespace

void sweep_footprints(const CandidateGeometry& g, const FootprintSpec& spec, std::size_t first, std::size_t last,
                      SweptFootprints& out) {
  out.first = first;
  out.count = last - first;
  const double radius = std::sqrt(spec.half_length * spec.half_length + spec.half_width * spec.half_width);
  std::size_t from = first;
  if (first == 0 && last > 0) {  // the footprint at t_0 itself
    out.cx[0] = g.x[0];
    out.cy[0] = g.y[0];
    out.half_length[0] = spec.half_length;
    out.half_width[0] = spec.half_width;
    out.radius[0] = radius;
    from = 1;
  }
  // Steps from >= 1 (step 0 is done above), so step i - 1 exists; entry i - first is step i.
  // The kernel may run on to whole vectors (entries below kRoom, steps below kMaxPoints).
  sweep_steps(from, vector_count(last, from), first, g.x, g.y, g.hx, g.hy, g.kappa, spec.half_length,
              spec.half_width, spec.kappa_step, spec.kappa_max, radius, out.cx, out.cy, out.half_length, out.half_width, out.radius);
  for (std::size_t j = out.count; j < kBroadChunk; ++j) {  // a short chunk: padded with its first
    out.cx[j] = out.cx[0];
    out.cy[j] = out.cy[0];
    out.radius[j] = out.radius[0];
  }
}

}  // namespace rtplan
