// The limits of a path as stretches split into bands across it (commonroad/band_stretches).
#include "commonroad/band_stretches.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <vector>

namespace rtplan::commonroad {
namespace {

using Row = std::vector<std::optional<double>>;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(BandStretches, OneLimitAcrossTheWholeWidthIsOneStretchAcrossIt) {
  BandStretches b(0.5, 2);
  for (std::size_t k = 0; k < 10; ++k) b.add(k, Row(5, 13.9));
  const std::vector<SpeedLimit> l = b.finish(1.0, 20.0);
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0].s_lo, 0.0);  // sample 0 covers -0.5..0.5, cut at the path's start
  EXPECT_EQ(l[0].s_hi, 9.5);
  EXPECT_EQ(l[0].v, 13.9);
  EXPECT_EQ(l[0].d_lo, -kInf);
  EXPECT_EQ(l[0].d_hi, kInf);
}

TEST(BandStretches, ALaneBesideWithItsOwnLimitIsABandOfItsOwn) {
  // Columns at -1, -0.5, 0, 0.5, 1 m: no limit on the right three, 8 m/s on the left two.
  BandStretches b(0.5, 2);
  b.add(0, {std::nullopt, std::nullopt, std::nullopt, 8.0, 8.0});
  b.add(1, {std::nullopt, std::nullopt, std::nullopt, 8.0, 8.0});
  b.add(2, {5.0, 5.0, 5.0, 5.0, 5.0});  // another stretch: other bands
  const std::vector<SpeedLimit> l = b.finish(1.0, 10.0);
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].s_hi, 1.5);
  EXPECT_EQ(l[0].d_lo, 0.25);  // half way between the columns at 0 and 0.5 m
  EXPECT_EQ(l[0].d_hi, kInf);
  EXPECT_EQ(l[0].v, 8.0);
  EXPECT_EQ(l[1].s_lo, 1.5);
  EXPECT_EQ(l[1].d_lo, -kInf);
}

TEST(BandStretches, WhereAnEdgeMovesTheLowerLimitGetsTheWiderBand) {
  BandStretches b(0.5, 2);
  b.add(0, {13.9, 13.9, 13.9, 8.0, 8.0});  // edge at 0.25 m
  b.add(1, {13.9, 13.9, 13.9, 13.9, 8.0});  // edge at 0.75 m
  b.add(2, {13.9, 13.9, 8.0, 8.0, 8.0});    // edge at -0.25 m
  const std::vector<SpeedLimit> l = b.finish(1.0, 10.0);
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].v, 13.9);
  EXPECT_EQ(l[0].d_hi, -0.25);
  EXPECT_EQ(l[1].v, 8.0);
  EXPECT_EQ(l[1].d_lo, -0.25);
}

TEST(BandStretches, BandsThatWouldCrossAreSplitAlongThePath) {
  // Two edges that move towards each other: merged, they would leave the middle band empty.
  BandStretches b(0.5, 2);
  b.add(0, {5.0, 10.0, 10.0, 10.0, 3.0});
  b.add(1, {5.0, 5.0, 5.0, 10.0, 3.0});
  b.add(2, {5.0, 10.0, 3.0, 3.0, 3.0});
  const std::vector<SpeedLimit> l = b.finish(1.0, 10.0);
  ASSERT_GT(l.size(), 3u);
  EXPECT_EQ(l[0].s_hi, l[3].s_lo);
}

TEST(BandStretches, EveryColumnIsHeldToNoMoreThanItsLimitAndNoTwoLimitsHoldAtAPoint) {
  // Seeded: random rows of a few limits; at each column's centre the limit given is at most
  // the column's own, and rules_error accepts the whole.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, 3);
  const double values[] = {3.0, 8.0, 13.9};
  for (int trial = 0; trial < 200; ++trial) {
    BandStretches b(0.5, 3);  // 7 columns, 4 samples: at most 28 limits, within kMaxSpeedLimits
    std::vector<Row> rows;
    for (std::size_t k = 0; k < 4; ++k) {
      Row r;
      for (int j = 0; j < 7; ++j) {
        const int v = pick(rng);
        r.push_back(v == 3 ? std::nullopt : std::optional<double>(values[v]));
      }
      rows.push_back(r);
      b.add(k, r);
    }
    const std::vector<SpeedLimit> l = b.finish(1.0, 4.0);
    const char* bad = rules_error(TrafficRules{l, {}});
    ASSERT_EQ(bad, nullptr) << "trial " << trial << ": " << bad;
    for (std::size_t k = 0; k < rows.size(); ++k)
      for (int j = 0; j < 7; ++j) {
        if (!rows[k][static_cast<std::size_t>(j)]) continue;
        const double got = limit_at(TrafficRules{l, {}}, static_cast<double>(k), (j - 3) * 0.5);
        EXPECT_GE(got, 0.0) << "trial " << trial << " k " << k << " j " << j;
        EXPECT_LE(got, *rows[k][static_cast<std::size_t>(j)]) << "trial " << trial << " k " << k << " j " << j;
      }
  }
}

}  // namespace
}  // namespace rtplan::commonroad
