#include "rtplan/cost.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <memory>
#include <vector>

#include "rtplan/obstacle_set.hpp"

namespace rtplan {
namespace {

/// J_prox of an ego standing at (s, d) = (50, 0) for n points next to one 4.5 x 1.8 car
/// standing at (50 + ds, dd) (both boxes aligned with the straight path).
double standing_prox(double ds, double dd, std::size_t n = 3) {
  auto path = std::make_unique<ReferencePath>();
  ErrorDetail e;
  EXPECT_EQ(path->init(std::vector<Point2>{{0, 0}, {100, 0}}, ReferenceConfig{}, e), PlanStatus::Ok);
  std::vector<Obstacle> obs(1);
  obs[0].current = {50.0 + ds, dd, 0.0};
  auto set = std::make_unique<ObstacleSet>();
  EXPECT_EQ(set->validate(obs, e), PlanStatus::Ok);
  set->prepare(obs, n, 0.1, *path, {50.0, 0.0}, 1e9);
  const double s[3] = {50.0, 50.0, 50.0}, d[3] = {0.0, 0.0, 0.0};
  return proximity_cost(s, d, n, *set, 2.254, 0.805, 2.0);
}

TEST(Cost, ProximityIsTheClearanceBetweenBoxesNotBoundingCircles) {
  // A car in the next lane, 3.5 m beside: 3.5 - 0.9 - 0.805 = 1.795 m clear, 0.205 m
  // inside prox_distance, per point 0.042 (bounding circles would say 1.5 m of overlap).
  EXPECT_NEAR(standing_prox(0.0, 3.5), 3 * 0.205 * 0.205, 1e-9);
  // 10 m ahead in the lane: 10 - 2.25 - 2.254 = 5.5 m clear, nothing.
  EXPECT_EQ(standing_prox(10.0, 0.0), 0.0);
  // Diagonally off a corner: the gaps 1.0 (along) and 1.0 (across) make 1.414 m.
  const double diag = 2.0 - std::sqrt(2.0);
  EXPECT_NEAR(standing_prox(2.25 + 2.254 + 1.0, 0.9 + 0.805 + 1.0), 3 * diag * diag, 1e-9);
  // Overlapping boxes: the deficit grows beyond prox_distance by the overlap (the larger
  // of the two negative gaps, here -0.5 m across).
  EXPECT_NEAR(standing_prox(0.0, 1.205), 3 * 2.5 * 2.5, 1e-9);
}

TEST(Cost, TrapezoidIsExactForLinearFunctions) {
  const double f[] = {0.0, 1.0, 2.0, 3.0, 4.0};  // f(t) = 10 t on dt = 0.1
  EXPECT_NEAR(trapezoid(f, 5, 0.1), 0.8, 1e-15);  // int_0^0.4 10 t dt
  EXPECT_EQ(trapezoid(f, 1, 0.1), 0.0);
}

TEST(Cost, VelocityCostPowers) {
  const double v[] = {10.0, 12.0, 15.0};
  const double zero[] = {0.0, 0.0, 0.0};
  CostTerms t;
  kinematic_costs(v, zero, zero, 3, 0.1, 12.0, 2, t);
  EXPECT_DOUBLE_EQ(t.vel, 4.0 + 0.0 + 9.0);
  kinematic_costs(v, zero, zero, 3, 0.1, 12.0, 1, t);
  EXPECT_DOUBLE_EQ(t.vel, 2.0 + 0.0 + 3.0);
  kinematic_costs(v, zero, zero, 3, 0.1, 12.0, 3, t);
  EXPECT_DOUBLE_EQ(t.vel, 8.0 + 0.0 + 27.0);
}

TEST(Cost, AccelerationCostsByHand) {
  // v = 10, kappa = 0.01: a_lat = 1 m/s^2 everywhere; a = 2 at every point.
  const double v[] = {10, 10, 10, 10};
  const double a[] = {2, 2, 2, 2};
  const double k[] = {0.01, 0.01, 0.01, 0.01};
  CostTerms t;
  kinematic_costs(v, a, k, 4, 0.5, 10.0, 2, t);
  EXPECT_NEAR(t.lat_acc, 1.0 * 1.5, 1e-12);  // int_0^1.5 1^2 dt
  EXPECT_NEAR(t.lon_acc, 4.0 * 1.5, 1e-12);
  EXPECT_EQ(t.vel, 0.0);
  // A ramp a(t) = t on dt = 1: trapezoid of a^2 = 0.5*0 + 1 + 4 + 0.5*9 = 9.5.
  const double ramp[] = {0, 1, 2, 3};
  kinematic_costs(v, ramp, k, 4, 1.0, 10.0, 2, t);
  EXPECT_DOUBLE_EQ(t.lon_acc, 9.5);
}

TEST(Cost, WeightedTotalUsesEveryWeight) {
  CostTerms t{1, 2, 3, 4, 5, 6, 0};
  CostConfig c;
  c.w_ref = 1;
  c.w_vel = 10;
  c.w_lat_acc = 100;
  c.w_lon_acc = 1000;
  c.w_lon_jerk = 10000;
  c.w_lat_jerk = 100000;
  EXPECT_DOUBLE_EQ(weighted_total(t, c), 1 + 20 + 300 + 4000 + 50000 + 600000);
}

TEST(Cost, SumSquares) {
  const double d[] = {1.0, -2.0, 0.5};
  EXPECT_DOUBLE_EQ(sum_squares(d, 3), 5.25);
}

TEST(Cost, ProximityCullingChangesNoBit) {
  // Seeded property: 200 random drives past 12 random moving obstacles; the proximity
  // cost with its culling (per obstacle and chunk, the s side shared per profile) equals
  // the sum over every obstacle at every point in the same order, to the bit.
  auto path = std::make_unique<ReferencePath>();
  ErrorDetail e;
  ASSERT_EQ(path->init(std::vector<Point2>{{0, 0}, {300, 0}}, ReferenceConfig{}, e), PlanStatus::Ok);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> pos(0.0, 200.0), lat(-6.0, 6.0), speed(-5.0, 20.0), len(1.0, 12.0);
  const std::size_t n = 31;
  auto set = std::make_unique<ObstacleSet>();
  int nonzero = 0;
  for (int run = 0; run < 200; ++run) {
    std::vector<Obstacle> obs(12);
    for (Obstacle& o : obs) {
      o.shape.length = len(rng);
      o.shape.width = 0.2 * len(rng);
      o.current = {pos(rng), lat(rng), 0.0};
      o.speed = speed(rng);
    }
    ASSERT_EQ(set->validate(obs, e), PlanStatus::Ok);
    set->prepare(obs, n, 0.1, *path, {100.0, 0.0}, 1e9);
    double s[n], d[n];
    const double s0 = pos(rng), v = 20.0 * std::uniform_real_distribution<double>(0.0, 1.0)(rng), d0 = lat(rng);
    for (std::size_t i = 0; i < n; ++i) {
      s[i] = s0 + v * 0.1 * static_cast<double>(i);
      d[i] = d0 * (1.0 - static_cast<double>(i) / 30.0);
    }
    const double hl = 2.254, hw = 0.805, prox = 2.0;
    double acc[n] = {};
    for (std::size_t k = 0; k < set->count; ++k)
      for (std::size_t i = 0; i < n; ++i) {
        const double gs = std::fabs(s[i] - set->s[k][i]) - (set->half_length[k] + hl);
        const double gd = std::fabs(d[i] - set->d[k][i]) - (set->half_width[k] + hw);
        const double ps = gs > 0.0 ? gs : 0.0, pd = gd > 0.0 ? gd : 0.0, inside = gs > gd ? gs : gd;
        const double deficit = prox - (std::sqrt(ps * ps + pd * pd) + (inside < 0.0 ? inside : 0.0));
        acc[i] += deficit > 0.0 ? deficit * deficit : 0.0;
      }
    double brute = 0.0;
    for (const double a : acc) brute += a;
    ProximityNear chunks;
    proximity_chunks(s, n, *set, hl, prox, chunks);
    const double culled = proximity_cost(s, d, n, *set, hl, hw, prox);
    const double shared = proximity_cost(s, d, n, *set, hl, hw, prox, chunks);
    EXPECT_EQ(std::memcmp(&culled, &brute, sizeof brute), 0) << "run " << run << ": " << culled << " vs " << brute;
    EXPECT_EQ(std::memcmp(&shared, &brute, sizeof brute), 0) << "run " << run;
    nonzero += brute > 0.0 ? 1 : 0;
  }
  EXPECT_GT(nonzero, 50);  // the drives do come near the traffic
}

}  // namespace
}  // namespace rtplan
