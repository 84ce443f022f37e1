// Seeded property tests of the planner over random paths, states and configurations.
//   rtplan_property_test [--count N] [--seed S] [gtest flags]
// Every case i uses the seed S + i; a failure prints that seed and the input, and
// `--count 1 --seed <it>` reproduces it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "rtplan/planner.hpp"
#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

std::uint64_t g_count = 200;
std::uint64_t g_seed = 1;

struct Case {
  std::vector<Point2> path;
  PlannerConfig config;
  PlannerInput input;
  std::string describe() const {
    std::ostringstream o;
    o.precision(17);
    o << "ego {x " << input.ego.x << ", y " << input.ego.y << ", theta " << input.ego.theta << ", v " << input.ego.v
      << ", a " << input.ego.a << ", kappa " << input.ego.kappa << "}, sampling t[" << config.sampling.t_min << ","
      << config.sampling.t_max << "]x" << config.sampling.t_count << " d[" << config.sampling.d_min << ","
      << config.sampling.d_max << "]x" << config.sampling.d_count << " v[" << config.sampling.v_min << ","
      << config.sampling.v_max << "]x" << config.sampling.v_count << ", steps " << config.horizon.steps
      << ", path of " << path.size() << " points from (" << path.front().x << "," << path.front().y << ")";
    return o.str();
  }
};

/// A random smooth road (straights and arcs with |kappa| <= 0.08), a random ego state
/// near it and a random sampling configuration.
Case random_case(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  Case c;
  double x = u(-100, 100), y = u(-100, 100), th = u(-M_PI, M_PI);
  c.path.push_back({x, y});
  double kappa = 0.0;
  for (int seg = 0; seg < 6; ++seg) {
    kappa = seg % 2 == 0 ? 0.0 : u(-0.06, 0.06);
    const double len = u(15.0, 40.0);
    for (double s = 1.0; s <= len; s += 1.0) {
      th += kappa;
      x += std::cos(th);
      y += std::sin(th);
      c.path.push_back({x, y});
    }
  }
  auto& sm = c.config.sampling;
  sm.t_min = u(1.0, 3.0);
  sm.t_max = sm.t_min + u(0.0, 3.0);
  sm.t_count = static_cast<std::uint32_t>(u(1, 5));
  sm.d_min = u(-4.0, 0.0);
  sm.d_max = u(0.0, 4.0);
  sm.d_count = static_cast<std::uint32_t>(u(1, 6));
  sm.v_min = u(0.0, 10.0);
  sm.v_max = sm.v_min + u(0.0, 20.0);
  sm.v_count = static_cast<std::uint32_t>(u(1, 6));
  c.config.horizon.steps = static_cast<std::uint32_t>(u(5, 50));
  // The ego somewhere along the first half of the road.
  const std::size_t k = static_cast<std::size_t>(u(2, static_cast<double>(c.path.size()) / 2));
  const Point2 a = c.path[k], b = c.path[k + 1];
  const double heading = std::atan2(b.y - a.y, b.x - a.x);
  const double off = u(-3.0, 3.0);
  c.input.ego = {a.x - off * std::sin(heading), a.y + off * std::cos(heading), heading + u(-0.4, 0.4),
                 u(0.0, 25.0), u(-3.0, 3.0), u(-0.05, 0.05)};
  c.input.desired_speed = u(0.0, 30.0);
  return c;
}

void check_limits(const Trajectory& t, const FeasibilityLimits& lim, const std::string& where) {
  for (std::size_t i = 1; i < t.size(); ++i) {
    const TrajectoryPoint& p = t[i];
    const TrajectoryPoint& q = t[i - 1];
    ASSERT_GE(p.v, 0.0) << where << " step " << i;
    ASSERT_LE(p.v, lim.v_max) << where << " step " << i;
    ASSERT_GE(p.a, lim.a_min) << where << " step " << i;
    ASSERT_LE(p.a, lim.a_max) << where << " step " << i;
    if (p.v > lim.v_switch) { ASSERT_LE(p.a * p.v, lim.power_limit * (1 + 1e-12)) << where << " step " << i; }
    ASSERT_LE(std::fabs(p.kappa), lim.kappa_max) << where << " step " << i;
    ASSERT_LE(std::fabs(p.kappa - q.kappa), lim.kappa_step_max * (1 + 1e-12)) << where << " step " << i;
    const double dpsi = std::fabs(pm::wrap_angle(p.theta - q.theta));
    ASSERT_LE(dpsi, lim.yaw_step_gain * std::fmax(p.v, q.v) * (1 + 1e-9) + 1e-12) << where << " step " << i;
  }
}

TEST(PlannerProperty, RandomInputsGiveValidDeterministicPlans) {
  auto planner = std::make_unique<Planner>();
  auto twin = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  auto out2 = std::make_unique<PlannerOutput>();
  std::uint64_t ok = 0, fallback = 0, errors = 0;
  for (std::uint64_t i = 0; i < g_count; ++i) {
    const std::uint64_t seed = g_seed + i;
    const Case c = random_case(seed);
    const std::string where = "seed " + std::to_string(seed) + ": " + c.describe();
    const PlanStatus init = planner->init(c.config, c.path);
    ASSERT_TRUE(init == PlanStatus::Ok || init == PlanStatus::PathSelfIntersecting ||
                init == PlanStatus::PathCurvatureTooHigh)
        << where << " init " << to_string(init) << " " << planner->last_error().what;
    if (init != PlanStatus::Ok) continue;
    const PlanStatus st = planner->plan(c.input, *out);
    if (!is_outcome(st)) {
      ASSERT_EQ(st, PlanStatus::OutsideProjectionDomain) << where;
      ASSERT_TRUE(out->trajectory.empty()) << where;
      ++errors;
      continue;
    }
    st == PlanStatus::Ok ? ++ok : ++fallback;
    const Trajectory& t = out->trajectory;
    ASSERT_EQ(t.size(), c.config.horizon.steps + 1) << where;
    for (const TrajectoryPoint& p : t)
      for (double v : {p.t, p.x, p.y, p.theta, p.v, p.a, p.kappa, p.s, p.d}) ASSERT_TRUE(std::isfinite(v)) << where;
    // Starts at the input state.
    ASSERT_NEAR(t[0].x, c.input.ego.x, 1e-6) << where;
    ASSERT_NEAR(t[0].y, c.input.ego.y, 1e-6) << where;
    ASSERT_NEAR(t[0].v, c.input.ego.v, 1e-6) << where;
    ASSERT_NEAR(pm::wrap_angle(t[0].theta - c.input.ego.theta), 0.0, 1e-6) << where;
    if (st == PlanStatus::Ok || st == PlanStatus::Fallback) check_limits(t, planner->limits(), where);
    // Deterministic: a second planner gives the same bits.
    ASSERT_EQ(twin->init(c.config, c.path), PlanStatus::Ok) << where;
    ASSERT_EQ(twin->plan(c.input, *out2), st) << where;
    ASSERT_EQ(std::memcmp(t.data(), out2->trajectory.data(), t.size() * sizeof(TrajectoryPoint)), 0) << where;
  }
  std::printf("property: %llu cases from seed %llu: %llu ok, %llu fallback/emergency, %llu outside domain\n",
              static_cast<unsigned long long>(g_count), static_cast<unsigned long long>(g_seed),
              static_cast<unsigned long long>(ok), static_cast<unsigned long long>(fallback),
              static_cast<unsigned long long>(errors));
  EXPECT_GT(ok, g_count / 4);
}

}  // namespace
}  // namespace rtplan

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--count") == 0) rtplan::g_count = std::strtoull(argv[i + 1], nullptr, 10);
    if (std::strcmp(argv[i], "--seed") == 0) rtplan::g_seed = std::strtoull(argv[i + 1], nullptr, 10);
  }
  return RUN_ALL_TESTS();
}
