#include "rtplan/sampler.hpp"

#include <gtest/gtest.h>

namespace rtplan {
namespace {

/// 4 samples per dimension (the paper's grid): the cases below are worked out on it.
SamplingConfig grid4() {
  SamplingConfig c;
  c.t_count = c.d_count = c.v_count = 4;
  return c;
}

TEST(Sampler, UniformSamplesOverEachRange) {
  SamplingConfig c = grid4();
  SampleSet s;
  make_samples(c, -3.0, 0.0, 50.0, s, -3.0);  // current values and target coincide with samples
  ASSERT_EQ(s.t.size(), 4u);
  EXPECT_DOUBLE_EQ(s.t[0], 0.8);
  EXPECT_DOUBLE_EQ(s.t[3], 5.0);
  EXPECT_DOUBLE_EQ(s.d[0], -3.0);
  EXPECT_DOUBLE_EQ(s.d[1], -1.0);
  EXPECT_DOUBLE_EQ(s.d[3], 3.0);
  EXPECT_DOUBLE_EQ(s.v[0], 0.0);
  EXPECT_DOUBLE_EQ(s.v[3], 20.0);
}

TEST(Sampler, AlwaysIncludesCurrentSpeedAndOffset) {
  SamplingConfig c = grid4();
  SampleSet s;
  make_samples(c, 0.8, 12.0, 50.0, s);
  EXPECT_EQ(s.d.size(), 4u);
  EXPECT_EQ(s.v.size(), 4u);
  EXPECT_DOUBLE_EQ(s.d[2], 0.8);   // replaced the nearest sample (1.0)
  EXPECT_DOUBLE_EQ(s.v[2], 12.0);  // replaced 13.33
  EXPECT_DOUBLE_EQ(s.d[0], -3.0);  // the range ends are kept
  EXPECT_DOUBLE_EQ(s.v[3], 20.0);
}

TEST(Sampler, LateralTargetIsSampledBesideTheCurrentOffset) {
  SamplingConfig c = grid4();
  SampleSet s;
  make_samples(c, 0.8, 12.0, 50.0, s);  // default target: the reference (d = 0)
  EXPECT_DOUBLE_EQ(s.d[2], 0.8);         // current offset replaced 1.0
  EXPECT_DOUBLE_EQ(s.d[1], 0.0);         // the target replaced -1.0, the nearest other sample
  make_samples(c, 0.8, 12.0, 50.0, s, 0.9);
  EXPECT_DOUBLE_EQ(s.d[2], 0.8);  // the current offset is kept even when the target is nearer
  EXPECT_DOUBLE_EQ(s.d[1], 0.9);  // the target takes the next nearest (-1.0 at 1.9 m; 3.0 is 2.1 m away)
}

TEST(Sampler, ATargetHalfWayBetweenTwoSamplesReplacesTheFirstWhateverItsRounding) {
  // d samples -3, -1, 1, 3; the current offset -3 keeps index 0; a lane-centre target of 0
  // is as far from -1 as from 1, and its rounding (a map 5 km away gave -1e-15 or +1e-13
  // for it) must not choose which of them it replaces.
  SamplingConfig c = grid4();
  for (const double rounding : {0.0, -1e-15, 1e-13, -1e-9}) {
    SampleSet s;
    make_samples(c, -3.0, 12.0, 50.0, s, rounding);
    EXPECT_DOUBLE_EQ(s.d[0], -3.0);
    EXPECT_DOUBLE_EQ(s.d[1], rounding) << rounding;  // -1 replaced, 1 kept: a map 5 km away
    EXPECT_DOUBLE_EQ(s.d[2], 1.0) << rounding;       // had given -1e-15 or +1e-13 for 0
  }
}

TEST(Sampler, CurrentSpeedOutsideRangeIsStillSampledButCapped) {
  SamplingConfig c = grid4();
  SampleSet s;
  make_samples(c, 0.0, 30.0, 25.0, s);
  EXPECT_DOUBLE_EQ(s.v[3], 25.0);
}

TEST(Sampler, SingleSampleIsTheMidpointOrCurrentValue) {
  SamplingConfig c = grid4();
  c.t_count = 1;
  c.d_count = 1;
  SampleSet s;
  make_samples(c, 0.4, 5.0, 50.0, s);
  EXPECT_DOUBLE_EQ(s.t[0], 2.9);  // the middle of [0.8, 5] s
  EXPECT_DOUBLE_EQ(s.d[0], 0.4);
}

}  // namespace
TEST(Sampler, DesiredSpeedIsSampledBesideTheCurrentSpeed) {
  SamplingConfig c = grid4();  // v samples 0, 6.67, 13.33, 20
  SampleSet s;
  make_samples(c, 0.0, 12.0, 50.0, s, 0.0, 5.0);
  EXPECT_DOUBLE_EQ(s.v[2], 12.0);  // the current speed replaced 13.33
  EXPECT_DOUBLE_EQ(s.v[1], 5.0);   // the desired speed replaced 6.67
  make_samples(c, 0.0, 12.0, 50.0, s, 0.0, 13.0);
  EXPECT_DOUBLE_EQ(s.v[2], 12.0);  // kept although 13 is nearer to it
  EXPECT_DOUBLE_EQ(s.v[1], 13.0);  // 6.67 (6.3 away) was nearer than 20 (7 away)
  make_samples(c, 0.0, 12.0, 15.0, s, 0.0, 30.0);
  EXPECT_DOUBLE_EQ(s.v[3], 15.0);  // capped at v_cap
}

}  // namespace rtplan
