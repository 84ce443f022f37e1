// path_speed_cap: an Autoware Path's velocities as the speed the car may ask for.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dds/path_speed_cap.hpp"

namespace rtplan::dds {
namespace {

struct StraightPath : ::testing::Test {
  void SetUp() override {
    for (int i = 0; i <= 100; ++i) centre.push_back({static_cast<double>(i), 0.0});
    speeds.assign(centre.size(), 10.0);
  }
  double cap(double x, double y = 0.5) const { return path_speed_cap(centre, speeds, {x, y}, 1.5); }
  std::vector<Point2> centre;
  std::vector<double> speeds;
};

TEST_F(StraightPath, TheVelocityWhereTheCarIs) {
  EXPECT_DOUBLE_EQ(cap(20.0), 10.0);
  for (std::size_t i = 50; i < speeds.size(); ++i) speeds[i] = 4.0;
  EXPECT_DOUBLE_EQ(cap(70.0), 4.0);
  speeds[30] = 6.0;  // between two points: interpolated
  speeds[31] = 8.0;
  EXPECT_NEAR(cap(30.25), 6.5, 1e-12);
}

TEST_F(StraightPath, AStopAheadIsBrakedForInTime) {
  speeds[80] = 0.0;  // a stop line at x = 80
  EXPECT_DOUBLE_EQ(cap(20.0), 10.0);  // 60 m ahead: braking from 10 m/s takes 33 m
  EXPECT_NEAR(cap(60.0), std::sqrt(2.0 * 1.5 * 20.0), 1e-9);
  EXPECT_NEAR(cap(79.0), std::sqrt(2.0 * 1.5 * 1.0), 1e-9);
  EXPECT_DOUBLE_EQ(cap(90.0), 10.0);  // behind the car: no longer a limit
}

TEST(PathSpeedCap, NoSpeedsNoCap) {
  const std::vector<Point2> centre{{0.0, 0.0}, {10.0, 0.0}};
  EXPECT_TRUE(std::isinf(path_speed_cap(centre, {}, {1.0, 0.0}, 1.5)));
}

}  // namespace
}  // namespace rtplan::dds
