// The refinement passes (SamplingConfig::refine_width, refine_speed): a gap narrower than
// the lateral grid's spacing is found by the second, finer pass, a speed between two of the
// grid's end speeds by the third, and only when the passes before find nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "rtplan/planner.hpp"
#include "rtplan/sampler.hpp"
#include "support/test_paths.hpp"

namespace rtplan {
namespace {

/// Two static walls along a straight road from x = 33 m to 83 m (13 m ahead of a car at
/// 15 m/s: too near to stop in front of them with a candidate of the grid): free are the lateral
/// offsets d in [0.25, 0.75] m for the default car (half width 0.805 m), between the
/// grid's samples 0 and 1 (d_min -3, d_max 3, d_count 7).
struct Corridor {
  Obstacle walls[2];
  Corridor() {
    for (Obstacle& w : walls) {
      w.current = {58.0, 0.0, 0.0};
      w.shape.length = 50.0;
      w.shape.width = 4.0;
    }
    walls[0].current.y = 0.75 + 0.805 + 2.0;   // left wall: inner edge at 1.555
    walls[1].current.y = 0.25 - 0.805 - 2.0;   // right wall: inner edge at -0.555
  }
};

PlanStatus plan_through(double refine_width, PlannerOutput& out) {
  auto planner = std::make_unique<Planner>();
  PlannerConfig config;
  config.sampling.refine_width = refine_width;
  EXPECT_EQ(planner->init(config, test::straight_path(300.0)), PlanStatus::Ok);
  static const Corridor corridor;
  PlannerInput in;
  in.ego = {20.0, 0.0, 0.0, 15.0, 0.0, 0.0};
  in.desired_speed = 15.0;
  in.obstacles = corridor.walls;
  return planner->plan(in, out);
}

TEST(Refinement, FindsTheGapBetweenTwoLateralSamples) {
  auto out = std::make_unique<PlannerOutput>();
  ASSERT_EQ(plan_through(1.0, *out), PlanStatus::Ok);
  const double d_end = out->trajectory[out->trajectory.size() - 1].d;
  EXPECT_GE(d_end, 0.25);
  EXPECT_LE(d_end, 0.75);
  // Both passes are counted: 336 of the grid, 336 refined.
  EXPECT_EQ(out->candidate_count, 2u * 336u);
}

TEST(Refinement, WithoutItTheGridFindsNothingFree) {
  auto out = std::make_unique<PlannerOutput>();
  const PlanStatus st = plan_through(0.0, *out);
  EXPECT_NE(st, PlanStatus::Ok) << to_string(st);
  EXPECT_EQ(out->candidate_count, 2u * 336u);  // the grid, then the speed pass (no speed is free either)
}

TEST(Refinement, OnlyRunsWhenTheGridHasNothingFree) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  ASSERT_EQ(planner->init(PlannerConfig{}, test::straight_path(300.0)), PlanStatus::Ok);
  PlannerInput in;
  in.ego = {20.0, 0.0, 0.0, 10.0, 0.0, 0.0};
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->candidate_count, 336u);
  // The bound counts the grid, both refinement passes and the pass that may break a rule.
  EXPECT_EQ(planner->max_candidates(), 4u * 462u);
}

/// Cars as wide as the lateral grid at 12 m/s, one 1.5 m (bumper to bumper) behind the ego
/// at 10 m/s, one 1 m ahead of it: free are only end speeds that stay between them, none of
/// the grid's (8.57, 10, 14.29 m/s around 12).
PlanStatus plan_between(double refine_speed, PlannerOutput& out) {
  const double lead_gap = 1.0, others_v = 12.0, rear_gap = 1.5;
  auto planner = std::make_unique<Planner>();
  PlannerConfig config;
  config.sampling.refine_speed = refine_speed;
  EXPECT_EQ(planner->init(config, test::straight_path(300.0)), PlanStatus::Ok);
  const double length = config.vehicle.length;
  Obstacle cars[2];
  for (Obstacle& c : cars) {
    c.shape.length = length;
    c.shape.width = 12.0;
    c.speed = others_v;
  }
  cars[0].current = {20.0 - length - rear_gap, 0.0, 0.0};
  cars[1].current = {20.0 + length + lead_gap, 0.0, 0.0};
  PlannerInput in;
  in.ego = {20.0, 0.0, 0.0, 10.0, 0.0, 0.0};
  in.desired_speed = 10.0;
  in.obstacles = cars;
  return planner->plan(in, out);
}

TEST(Refinement, FindsTheSpeedBetweenAFollowerAndALeader) {
  auto out = std::make_unique<PlannerOutput>();
  ASSERT_EQ(plan_between(4.0, *out), PlanStatus::Ok) << "the third pass finds a speed between them";
  EXPECT_GT(out->trajectory[out->trajectory.size() - 1].v, 11.0);
  EXPECT_LT(out->trajectory[out->trajectory.size() - 1].v, 13.5);
  EXPECT_EQ(out->candidate_count, 3u * 336u);
  EXPECT_NE(plan_between(0.0, *out), PlanStatus::Ok) << "without it nothing is free";
}

TEST(Refinement, SpeedSamplesSpanTheWidthAroundTheCurrentSpeedWithinZeroAndTheCap) {
  SamplingConfig c;  // 8 speeds, refine_speed 4
  SampleSet s;
  refine_speed_samples(c, 10.3, 20.0, s);
  ASSERT_EQ(s.v.size(), 8u);
  EXPECT_DOUBLE_EQ(s.v[0], 6.3);
  EXPECT_DOUBLE_EQ(s.v[s.v.size() - 1], 14.3);
  EXPECT_NE(std::find(s.v.begin(), s.v.end(), 10.3), s.v.end());
  refine_speed_samples(c, 1.0, 20.0, s);  // clipped at a standstill and at the cap
  EXPECT_DOUBLE_EQ(s.v[0], 0.0);
  refine_speed_samples(c, 19.0, 20.0, s);
  EXPECT_DOUBLE_EQ(s.v[s.v.size() - 1], 20.0);
}

TEST(Refinement, SamplesSpanTheWidthAroundTheCurrentOffsetWithinTheGrid) {
  SamplingConfig c;  // d in [-3, 3], 7 samples
  SampleSet s;
  refine_lateral_samples(c, 0.4, s);
  ASSERT_EQ(s.d.size(), 7u);
  EXPECT_DOUBLE_EQ(s.d[0], 0.4 - 1.0);
  EXPECT_DOUBLE_EQ(s.d[6], 0.4 + 1.0);
  bool has_now = false;
  for (double d : s.d) has_now = has_now || d == 0.4;
  EXPECT_TRUE(has_now);
  // Near the grid's edge: clipped to it (no candidate reaches beyond the grid's envelope).
  refine_lateral_samples(c, 2.6, s);
  EXPECT_DOUBLE_EQ(s.d[6], 3.0);
  EXPECT_DOUBLE_EQ(s.d[0], 1.6);
  // Beyond it (a start outside [d_min, d_max]): d_now is the envelope's edge.
  refine_lateral_samples(c, 3.5, s);
  EXPECT_DOUBLE_EQ(s.d[6], 3.5);
  EXPECT_DOUBLE_EQ(s.d[0], 2.5);
}

}  // namespace
}  // namespace rtplan
