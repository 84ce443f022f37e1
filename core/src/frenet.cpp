#include "rtplan/frenet.hpp"

#include "rtplan/portable_math.hpp"

namespace rtplan {

CartesianState to_cartesian(const RefPoint& r, const FrenetState& f) {
  const double s_dot = f.s_dot > kMinSDot ? f.s_dot : kMinSDot;
  const FrenetKinematics k = frenet_kinematics(r, f.s_dot, f.s_ddot, 1.0 / s_dot, f.d, f.d_dot, f.d_ddot);
  CartesianState c;
  c.x = r.x - f.d * r.sin_theta;
  c.y = r.y + f.d * r.cos_theta;
  c.theta = frenet_heading(r, k);
  c.v = k.v;
  c.a = k.a;
  c.kappa = k.kappa;
  return c;
}

double frenet_heading(const RefPoint& r, const FrenetKinematics& k) {
  // The heading vector: the path tangent rotated by the angle of (q, d'); no wrapping needed.
  return pm::atan2(r.sin_theta * k.q + r.cos_theta * k.dp, r.cos_theta * k.q - r.sin_theta * k.dp);
}

PlanStatus to_frenet(const Projection& p, const CartesianState& c, FrenetState& out) {
  const RefPoint& r = p.ref;
  const double ct = pm::cos(c.theta);
  const double st = pm::sin(c.theta);
  // Heading relative to the path tangent, as cosine and sine.
  const double cd = ct * r.cos_theta + st * r.sin_theta;
  const double sd = st * r.cos_theta - ct * r.sin_theta;
  const double q = 1.0 - r.kappa * p.d;
  if (!(cd > 1e-6) || !(q > 0.0)) return PlanStatus::OutsideProjectionDomain;
  const double tan_d = sd / cd;
  const double dp = q * tan_d;
  const double g = r.dkappa * p.d + r.kappa * dp;
  const double kq = c.kappa * q / cd - r.kappa;  // = (dtheta)' , the relative heading rate
  const double dpp = -g * tan_d + q / (cd * cd) * kq;
  out.s = p.s;
  out.d = p.d;
  out.s_dot = c.v * cd / q;
  out.d_dot = c.v * sd;
  out.s_ddot = (c.a * cd - out.s_dot * out.s_dot * (dp * kq - g)) / q;
  out.d_ddot = dpp * out.s_dot * out.s_dot + dp * out.s_ddot;
  out.d_prime = dp;
  out.d_pprime = dpp;
  return PlanStatus::Ok;
}

}  // namespace rtplan
