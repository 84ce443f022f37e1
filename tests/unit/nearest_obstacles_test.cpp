// The one policy for the obstacles a cycle keeps: the nearest, ties to the first offered.
#include "rtplan/nearest_obstacles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace rtplan {
namespace {

TEST(NearestObstacles, KeepsTheNearestInTheOrderTheyWereOffered) {
  NearestObstacles n({0.0, 0.0}, 3);
  const Point2 at[] = {{10, 0}, {1, 0}, {0, 50}, {-2, 0}, {0, 3}, {7, 7}};
  for (std::size_t i = 0; i < 6; ++i) n.offer(i, at[i]);
  const auto k = n.kept();
  EXPECT_EQ(std::vector<std::size_t>(k.begin(), k.end()), (std::vector<std::size_t>{1, 3, 4}));
  EXPECT_EQ(n.offered(), 6u);
}

TEST(NearestObstacles, ATieGoesToTheFirstOfferedAndFewerThanKeepAreAllKept) {
  NearestObstacles tie({0.0, 0.0}, 2);
  tie.offer(0, {5, 0});
  tie.offer(1, {0, 5});
  tie.offer(2, {-5, 0});
  const auto k = tie.kept();
  EXPECT_EQ(std::vector<std::size_t>(k.begin(), k.end()), (std::vector<std::size_t>{0, 1}));
  NearestObstacles few({1.0, 1.0}, 10);
  few.offer(4, {100, 100});
  few.offer(9, {1, 1});
  EXPECT_EQ(few.kept().size(), 2u);
  EXPECT_EQ(NearestObstacles({0, 0}, 0).kept().size(), 0u);
  EXPECT_EQ(NearestObstacles({0, 0}, kMaxObstacles + 5).kept().size(), 0u);
}

TEST(NearestObstacles, AgreesWithAStableSortByDistanceOnRandomScenes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  std::uniform_int_distribution<int> grid(-5, 5);  // many equal distances
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(rng() % 300), keep = 1 + rng() % kMaxObstacles;
    std::vector<Point2> p(n);
    for (Point2& q : p) q = trial % 2 ? Point2{u(rng), u(rng)} : Point2{1.0 * grid(rng), 1.0 * grid(rng)};
    NearestObstacles sel({0.5, -0.25}, keep);
    for (std::size_t i = 0; i < n; ++i) sel.offer(i, p[i]);
    std::vector<std::size_t> idx(n);
    for (std::size_t i = 0; i < n; ++i) idx[i] = i;
    auto d2 = [&](std::size_t i) { return (p[i].x - 0.5) * (p[i].x - 0.5) + (p[i].y + 0.25) * (p[i].y + 0.25); };
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return d2(a) < d2(b); });
    idx.resize(std::min(n, keep));
    std::sort(idx.begin(), idx.end());
    const auto k = sel.kept();
    ASSERT_EQ(std::vector<std::size_t>(k.begin(), k.end()), idx) << "trial " << trial;
  }
}

}  // namespace
}  // namespace rtplan
