#include "rtplan/fixed_vector.hpp"

#include <gtest/gtest.h>

namespace rtplan {
namespace {

int sum_through_view(FixedVectorView<int> v) {
  int s = 0;
  for (std::size_t i = 0; i < v.size(); ++i) s += v[i];
  v.push_back(100);
  return s;
}

TEST(FixedVector, PushBackStopsAtCapacity) {
  FixedVector<int, 3> v;
  EXPECT_TRUE(v.push_back(1));
  EXPECT_TRUE(v.push_back(2));
  EXPECT_TRUE(v.push_back(3));
  EXPECT_FALSE(v.push_back(4));
  EXPECT_EQ(v.size(), 3u);
  EXPECT_EQ(v.back(), 3);
  EXPECT_FALSE(v.resize(4));
  EXPECT_TRUE(v.resize(1));
  EXPECT_EQ(v.size(), 1u);
}

TEST(FixedVector, ViewErasesCapacity) {
  FixedVector<int, 8> v;
  v.push_back(5);
  v.push_back(6);
  EXPECT_EQ(sum_through_view(v.view()), 11);
  EXPECT_EQ(v.size(), 3u);
  EXPECT_EQ(v[2], 100);
  EXPECT_EQ(v.view().capacity(), 8u);
}

}  // namespace
}  // namespace rtplan
