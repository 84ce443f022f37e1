#include "rtplan/sampler.hpp"

#include <gtest/gtest.h>

namespace rtplan {
namespace {

TEST(Sampler, UniformSamplesOverEachRange) {
  SamplingConfig c;
  SampleSet s;
  make_samples(c, -3.0, 0.0, 50.0, s);  // current values coincide with samples
  ASSERT_EQ(s.t.size(), 4u);
  EXPECT_DOUBLE_EQ(s.t[0], 2.0);
  EXPECT_DOUBLE_EQ(s.t[3], 5.0);
  EXPECT_DOUBLE_EQ(s.d[0], -3.0);
  EXPECT_DOUBLE_EQ(s.d[1], -1.0);
  EXPECT_DOUBLE_EQ(s.d[3], 3.0);
  EXPECT_DOUBLE_EQ(s.v[0], 0.0);
  EXPECT_DOUBLE_EQ(s.v[3], 20.0);
}

TEST(Sampler, AlwaysIncludesCurrentSpeedAndOffset) {
  SamplingConfig c;
  SampleSet s;
  make_samples(c, 0.8, 12.0, 50.0, s);
  EXPECT_EQ(s.d.size(), 4u);
  EXPECT_EQ(s.v.size(), 4u);
  EXPECT_DOUBLE_EQ(s.d[2], 0.8);   // replaced the nearest sample (1.0)
  EXPECT_DOUBLE_EQ(s.v[2], 12.0);  // replaced 13.33
  EXPECT_DOUBLE_EQ(s.d[0], -3.0);  // the range ends are kept
  EXPECT_DOUBLE_EQ(s.v[3], 20.0);
}

TEST(Sampler, CurrentSpeedOutsideRangeIsStillSampledButCapped) {
  SamplingConfig c;
  SampleSet s;
  make_samples(c, 0.0, 30.0, 25.0, s);
  EXPECT_DOUBLE_EQ(s.v[3], 25.0);
}

TEST(Sampler, SingleSampleIsTheMidpointOrCurrentValue) {
  SamplingConfig c;
  c.t_count = 1;
  c.d_count = 1;
  SampleSet s;
  make_samples(c, 0.4, 5.0, 50.0, s);
  EXPECT_DOUBLE_EQ(s.t[0], 3.5);
  EXPECT_DOUBLE_EQ(s.d[0], 0.4);
}

}  // namespace
}  // namespace rtplan
