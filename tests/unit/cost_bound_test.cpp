// The cost bound of the lazy selection: never above the cost the planner computes (rounding
// included), and not trivially low.
#include "rtplan/cost_bound.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rtplan/cost.hpp"
#include "rtplan/frenet.hpp"

namespace rtplan {
namespace {

struct SpeedCase {
  double s_dot[kMaxPoints], s_ddot[kMaxPoints], inv_s_dot[kMaxPoints], kappa[kMaxPoints], dkappa[kMaxPoints];
  double d[kMaxPoints], d_dot[kMaxPoints], d_ddot[kMaxPoints];
  double v[kMaxPoints], a[kMaxPoints], k[kMaxPoints];
  std::size_t n = 0;
  /// The planner's speed, acceleration and curvature of every point (frenet_kinematics).
  void kinematics() {
    for (std::size_t i = 0; i < n; ++i) {
      const RefPoint r{0.0, 0.0, 0.0, 1.0, 0.0, kappa[i], dkappa[i]};
      const FrenetKinematics fk = frenet_kinematics(r, s_dot[i], s_ddot[i], inv_s_dot[i], d[i], d_dot[i], d_ddot[i]);
      v[i] = fk.v;
      a[i] = fk.a;
      k[i] = fk.kappa;
    }
  }
  double exact(double v_des, int p) const {
    CostTerms t;
    kinematic_costs(v, a, k, n, 0.1, v_des, p, t);
    return t.vel;
  }
  double bound(double v_des, int p, double slack) const {
    return speed_cost_bound(s_dot, kappa, d, d_dot, n, v_des, slack, p);
  }
};

TEST(CostBound, NeverAboveTheSpeedCostOfTheKinematics) {
  std::mt19937_64 rng(7);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  constexpr double kVMax = 50.0;
  int tight = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    SpeedCase c;
    c.n = 1 + static_cast<std::size_t>(u(0, static_cast<double>(kMaxPoints)));
    const bool straight = trial % 4 == 0;  // kappa_r = 0, no lateral speed: the bound is exact
    for (std::size_t i = 0; i < c.n; ++i) {
      c.s_dot[i] = trial % 7 == 0 ? u(0.0, 0.01) : u(0.0, 30.0);
      c.s_ddot[i] = u(-5.0, 3.0);
      c.inv_s_dot[i] = 1.0 / std::fmax(c.s_dot[i], kMinSDot);
      c.kappa[i] = straight ? 0.0 : u(-0.15, 0.15);
      c.dkappa[i] = u(-0.02, 0.02);
      c.d[i] = u(-6.0, 6.0);  // q = 1 - kappa_r d > 0 (|kappa_r d| < 1)
      c.d_dot[i] = straight ? 0.0 : u(-3.0, 3.0);
      c.d_ddot[i] = u(-2.0, 2.0);
    }
    c.kinematics();
    const double v_des = trial % 5 == 0 ? c.s_dot[0] : u(0.0, 35.0);
    const int p = trial % 11 == 0 ? 1 + static_cast<int>(u(0, 4)) : 2;
    const double exact = c.exact(v_des, p);
    const double bound = c.bound(v_des, p, kSpeedBoundSlack * kVMax) * (1.0 - kCostBoundShrink);
    ASSERT_LE(bound, exact) << "trial " << trial << " n " << c.n << " p " << p;
    ASSERT_GE(bound, 0.0) << "trial " << trial;
    if (straight && exact > 1.0) {
      EXPECT_NEAR(bound, exact, 1e-6 * exact) << "trial " << trial;  // v = s_dot: nothing to lose
      ++tight;
    }
  }
  EXPECT_GT(tight, 1000);
}

TEST(CostBound, TheSpeedIntervalHoldsTheSpeed) {
  // One point: v_des at the interval's ends gives no cost; beyond them the distance.
  SpeedCase c;
  c.n = 1;
  c.s_dot[0] = 10.0;
  c.kappa[0] = 0.1;
  c.d[0] = 2.0;     // q in [0.8, 1.2]: v in [8, 12 + 1]
  c.d_dot[0] = 1.0;
  EXPECT_EQ(c.bound(9.0, 2, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(c.bound(5.0, 2, 0.0), 9.0);   // 8 - 5
  EXPECT_DOUBLE_EQ(c.bound(16.0, 2, 0.0), 9.0);  // 16 - 13
  EXPECT_DOUBLE_EQ(c.bound(16.0, 3, 0.0), 27.0);
  EXPECT_DOUBLE_EQ(c.bound(16.0, 2, 1.0), 4.0);  // the slack comes off the error
}

}  // namespace
}  // namespace rtplan
