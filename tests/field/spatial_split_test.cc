// Splitting linear-assignment slots into the pieces that touch on the ground plan.

#include <gtest/gtest.h>

#include <set>

#include "aerial_lift/core/error.h"
#include "aerial_lift/field/spatial_split.h"

namespace aerial_lift {
namespace {

// A filled square of points, spacing 1 m, with its lower-left corner at (x, y).
void addRoof(std::vector<Eigen::Vector2d>& xy, std::vector<int>& groups, double x, double y, int size, int group) {
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) xy.emplace_back(x + i, y + j), groups.push_back(group);
}

TEST(SpatialSplit, FarApartRoofsOfOneSlotBecomeTwoPiecesAndNearOnesStayOne) {
  std::vector<Eigen::Vector2d> xy;
  std::vector<int> groups;
  addRoof(xy, groups, 0, 0, 10, 0);     // slot 0, here...
  addRoof(xy, groups, 200, 50, 10, 0);  // ...and 200 m away
  addRoof(xy, groups, 300, 0, 10, 1);   // slot 1: one roof with a 1.5 m gap in it
  addRoof(xy, groups, 310.5, 0, 10, 1);
  const std::vector<int> labels = splitGroupsSpatially(xy, groups, 2.0, 20);
  ASSERT_EQ(labels.size(), xy.size());
  std::set<int> first(labels.begin(), labels.begin() + 100), second(labels.begin() + 100, labels.begin() + 200),
      third(labels.begin() + 200, labels.end());
  ASSERT_EQ(first.size(), 1u);
  ASSERT_EQ(second.size(), 1u);
  ASSERT_EQ(third.size(), 1u);
  EXPECT_NE(*first.begin(), *second.begin());
  EXPECT_NE(*first.begin(), *third.begin());
  EXPECT_NE(*second.begin(), *third.begin());
  std::set<int> all(labels.begin(), labels.end());
  EXPECT_EQ(all, (std::set<int>{0, 1, 2}));  // dense labels
}

TEST(SpatialSplit, SmallPiecesAndUngroupedPointsAreNoise) {
  std::vector<Eigen::Vector2d> xy;
  std::vector<int> groups;
  addRoof(xy, groups, 0, 0, 10, 3);
  addRoof(xy, groups, 100, 100, 2, 3);  // 4 points: below the minimum
  xy.emplace_back(5, 5), groups.push_back(-1);
  const std::vector<int> labels = splitGroupsSpatially(xy, groups, 2.0, 5);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(labels[i], 0);
  for (std::size_t i = 100; i < labels.size(); ++i) EXPECT_EQ(labels[i], -1);
}

TEST(SpatialSplit, BadArgumentsAreErrors) {
  EXPECT_THROW(splitGroupsSpatially({{0, 0}}, {}, 2.0, 1), Error);
  EXPECT_THROW(splitGroupsSpatially({{0, 0}}, {0}, 0.0, 1), Error);
}

}  // namespace
}  // namespace aerial_lift
