// Grouping in the ground plan on nadir views of two touching flat buildings that the masks cut
// differently in every view and sometimes merge.

#include "aerial_lift/fusion/plan_grouping.h"

#include <gtest/gtest.h>

#include "aerial_lift/fusion/instance_grouping.h"
#include "flat_views.h"

namespace aerial_lift {
namespace {

// Building A covers x in [-10, 0), building B x in [0, 10), both y in [-5, 5) (metres, z = 0).
// View k cuts A at x = cut(k) into two masks (1, 2); B is mask 3; in `merged` views A and B are one mask 1.
GroupingView maskedView(testing::FlatViews& views, int k, bool merged) {
  GroupingView view{views.add(0.5 * (k % 5), 0.5 * (k % 3), 30), cv::Mat1i(30, 40, 0)};
  const double cut = -8.0 + (k * 37) % 7;
  for (int r = 0; r < 30; ++r)
    for (int c = 0; c < 40; ++c) {
      const Eigen::Vector3d p = backProject(view.depth, r * 40 + c);
      if (std::abs(p.y()) >= 5 || std::abs(p.x()) >= 10) continue;
      view.masks(r, c) = merged ? 1 : p.x() >= 0 ? 3 : p.x() < cut ? 1 : 2;
    }
  return view;
}

TEST(PlanGrouping, PiecesCutDifferentlyInEveryViewAreOneBuildingAndTouchingBuildingsStayTwo) {
  testing::FlatViews flat;
  std::vector<GroupingView> views;
  for (int k = 0; k < 12; ++k) views.push_back(maskedView(flat, k, k == 3 || k == 7));
  PlanGroupingOptions options;
  options.cell_m = 1.0;
  const PlanGroupingResult result = groupInPlan(views, options);
  ASSERT_EQ(result.groups.size(), views.size());
  EXPECT_EQ(result.group_count, 2);
  int a_id = 0, b_id = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    std::map<int, int> a, b;  // group id -> pixels
    for (int r = 0; r < 30; ++r)
      for (int c = 0; c < 40; ++c) {
        const Eigen::Vector3d p = backProject(views[v].depth, r * 40 + c);
        const int g = result.groups[v](r, c);
        if (std::abs(p.y()) >= 5 || std::abs(p.x()) >= 10) {
          EXPECT_EQ(g, 0) << "no mask, no group";
          continue;
        }
        // One pixel column either side of the border may fall into the neighbour's cells.
        if (std::abs(p.x()) < 1.0) continue;
        ++(p.x() < 0 ? a : b)[g];
      }
    ASSERT_EQ(a.size(), 1u) << "view " << v << ": building A is one group";
    ASSERT_EQ(b.size(), 1u) << "view " << v;
    if (v == 0) a_id = a.begin()->first, b_id = b.begin()->first;
    EXPECT_EQ(a.begin()->first, a_id) << "the same id in every view";
    EXPECT_EQ(b.begin()->first, b_id);
  }
  EXPECT_NE(a_id, 0);
  EXPECT_NE(b_id, 0);
  EXPECT_NE(a_id, b_id) << "merged in 2 views of 12: still two buildings";
}

TEST(PlanGrouping, BuildingsMergedInMostViewsAreOneAndTinyGroupsAreDropped) {
  testing::FlatViews flat;
  std::vector<GroupingView> views;
  for (int k = 0; k < 8; ++k) views.push_back(maskedView(flat, k, k % 4 != 0));
  // A 3 x 3 m shed east of B in every view: under the 50 m2 of a group.
  for (GroupingView& view : views)
    for (int r = 0; r < 30; ++r)
      for (int c = 0; c < 40; ++c) {
        const Eigen::Vector3d p = backProject(view.depth, r * 40 + c);
        if (p.x() >= 14 && p.x() < 17 && std::abs(p.y()) < 1.5) view.masks(r, c) = 9;
      }
  PlanGroupingOptions options;
  options.cell_m = 1.0;
  const PlanGroupingResult result = groupInPlan(views, options);
  EXPECT_EQ(result.group_count, 1);
  options.min_area_m2 = 4.0;
  EXPECT_EQ(groupInPlan(views, options).group_count, 2);
  // No masks at all: no groups, empty maps of the views' sizes.
  for (GroupingView& view : views) view.masks.setTo(0);
  const PlanGroupingResult none = groupInPlan(views, options);
  EXPECT_EQ(none.group_count, 0);
  ASSERT_EQ(none.groups.size(), views.size());
  EXPECT_EQ(none.groups[0].size(), views[0].masks.size());
}

}  // namespace
}  // namespace aerial_lift
