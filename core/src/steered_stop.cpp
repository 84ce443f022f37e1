#include "rtplan/steered_stop.hpp"

#include <cmath>

#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

/// A critically damped tracking law settles in about four of its time constants.
constexpr double kTimeConstantsToSettle = 4.0;

double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

/// The integrated state of one step.
struct StopState {
  double x, y, theta, hx, hy, v, kappa;
};

/// The curvature of the next step: the tracking law's wish, then the steering rate, the
/// steering angle and the friction circle at speed v, in that order of precedence (the
/// friction circle last: no step may need more grip than the tyres have).
double next_curvature(const StopState& st, const Projection& p, const FeasibilityLimits& lim,
                      const SteeredStopSpec& spec) {
  // The preview distance over the speed is the law's time constant.
  double preview = st.v * spec.settle_time / kTimeConstantsToSettle;
  if (preview < spec.min_preview) preview = spec.min_preview;
  const double heading_error = pm::wrap_angle(st.theta - p.ref.theta);
  const double wish = p.ref.kappa - 2.0 * heading_error / preview - (p.d - spec.hold_d) / (preview * preview);
  double k = clamp(wish, st.kappa - lim.kappa_step_max, st.kappa + lim.kappa_step_max);
  k = clamp(k, -lim.kappa_max, lim.kappa_max);
  const double v2 = st.v * st.v;
  const double a_lat_cap = lim.a_lat_max < lim.friction_max ? lim.a_lat_max : lim.friction_max;
  if (v2 > 0.0) k = clamp(k, -a_lat_cap / v2, a_lat_cap / v2);
  return k;
}

void write_geometry(const StopState& st, const Projection& p, std::size_t i, CandidateGeometry& g, double* d_abs) {
  g.x[i] = st.x;
  g.y[i] = st.y;
  g.hx[i] = st.hx;
  g.hy[i] = st.hy;
  g.kappa[i] = st.kappa;
  g.s[i] = p.s;
  g.d[i] = p.d;
  g.rel_cos[i] = st.hx * p.ref.cos_theta + st.hy * p.ref.sin_theta;
  g.rel_sin[i] = st.hy * p.ref.cos_theta - st.hx * p.ref.sin_theta;
  d_abs[i] = std::fabs(p.d);
}

}  // namespace

void build_steered_stop(const CartesianState& ego, const ReferencePath& path, const FeasibilityLimits& lim,
                        const SteeredStopSpec& spec, Trajectory& out, CandidateGeometry& g, double* d_abs) {
  StopState st{ego.x, ego.y, ego.theta, pm::cos(ego.theta), pm::sin(ego.theta), ego.v > 0.0 ? ego.v : 0.0,
               clamp(ego.kappa, -lim.kappa_max, lim.kappa_max)};
  Projection p{};
  if (path.project_near(st.x, st.y, spec.s_start, p) != PlanStatus::Ok) p.s = spec.s_start;
  out.clear();
  out.push_back({0.0, st.x, st.y, pm::wrap_angle(st.theta), st.v, ego.a, st.kappa, p.s, p.d});
  g.points = spec.points;
  write_geometry(st, p, 0, g, d_abs);
  for (std::size_t i = 1; i < spec.points; ++i) {
    st.kappa = next_curvature(st, p, lim, spec);
    // The deceleration: what the friction circle leaves beside the lateral acceleration.
    const double a_lat = st.kappa * st.v * st.v;
    const double room = lim.friction_sq - a_lat * a_lat;
    double brake = room > 0.0 ? std::sqrt(room) : 0.0;
    if (brake > spec.decel) brake = spec.decel;
    double v_next = st.v - brake * spec.dt;
    double ds = 0.5 * (st.v + v_next) * spec.dt;
    if (v_next <= 0.0) {  // stands within the step
      v_next = 0.0;
      ds = brake > 0.0 ? 0.5 * st.v * st.v / brake : 0.0;
    }
    // Along the arc of curvature kappa: the chord in the direction of the mid-step heading.
    const double turn = st.kappa * ds;
    // (The portable functions, not the path's series: a turn per step is not bounded by a
    // path's sample spacing.)
    double c = pm::cos(0.5 * turn), s = pm::sin(0.5 * turn);
    st.x += ds * (st.hx * c - st.hy * s);
    st.y += ds * (st.hy * c + st.hx * s);
    c = pm::cos(turn);
    s = pm::sin(turn);
    const double hx = st.hx * c - st.hy * s;
    st.hy = st.hy * c + st.hx * s;
    st.hx = hx;
    st.theta += turn;
    const double a = (v_next - st.v) / spec.dt;
    st.v = v_next;
    Projection next{};
    if (path.project_near(st.x, st.y, p.s, next) == PlanStatus::Ok) p = next;
    out.push_back({static_cast<double>(i) * spec.dt, st.x, st.y, pm::wrap_angle(st.theta), st.v, a, st.kappa, p.s, p.d});
    write_geometry(st, p, i, g, d_abs);
  }
}

}  // namespace rtplan
