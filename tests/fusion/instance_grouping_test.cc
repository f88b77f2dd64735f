#include "aerial_lift/fusion/instance_grouping.h"

#include <gtest/gtest.h>

#include "aerial_lift/fusion/mask_filter.h"
#include "flat_views.h"

namespace aerial_lift {
namespace {

TEST(MaskFilter, NestedMaskOfAFlatBuildingIsDroppedIntoItsParent) {
  testing::FlatViews views;
  const DepthView view = views.add(0, 0, 100);
  cv::Mat1w ids(30, 40, static_cast<unsigned short>(0));
  ids(cv::Rect(5, 5, 20, 15)).setTo(1);
  ids(cv::Rect(10, 8, 4, 4)).setTo(2);  // a rooftop structure
  ids(cv::Rect(30, 20, 5, 5)).setTo(3);  // a separate mask, not nested
  const MaskFilterResult flat = filterNestedMasks(samMasksFromIdMap(ids), view, 10.0);
  EXPECT_EQ(flat.dropped, 1);
  ASSERT_EQ(flat.masks.masks.size(), 2u);
  EXPECT_EQ(flat.masks.masks[0].area, 20 * 15);  // the parent took the nested pixels

  // A parent spanning 30 m of altitude is no single flat building: its nested mask stays.
  DepthView tall = view;
  tall.depth = view.depth.clone();
  tall.depth(cv::Rect(5, 5, 8, 15)).setTo(70.0f);
  EXPECT_EQ(filterNestedMasks(samMasksFromIdMap(ids), tall, 10.0).dropped, 0);
}

TEST(InstanceGrouping, PiecesOfOneBuildingInOneViewAreGroupedByAnotherView) {
  testing::FlatViews views;
  GroupingView split{views.add(0, 0, 100), cv::Mat1i(30, 40, 0)};
  GroupingView whole{views.add(2, 0, 100), cv::Mat1i(30, 40, 0)};
  // A 16x12 m building at x in [-8, 8]: view 1 cut it in two, view 2 (2 m east) saw it whole.
  split.masks(cv::Rect(15, 9, 5, 12)).setTo(1);
  split.masks(cv::Rect(20, 9, 5, 12)).setTo(2);
  split.masks(cv::Rect(30, 2, 4, 4)).setTo(3);  // another building
  whole.masks(cv::Rect(14, 9, 10, 12)).setTo(7);
  const cv::Mat1i groups = groupView(split, {&whole}, GroupingOptions{});
  EXPECT_EQ(groups(12, 16), groups(12, 23)) << "the two pieces form one group";
  EXPECT_NE(groups(12, 16), 0);
  EXPECT_NE(groups(3, 31), groups(12, 16));
  EXPECT_EQ(groups(0, 0), 0);
  // Without the other view the pieces stay apart.
  const cv::Mat1i alone = groupView(split, {}, GroupingOptions{});
  EXPECT_NE(alone(12, 16), alone(12, 23));
}

TEST(InstanceGrouping, OverlappingViewsComeFromTheirGroundFootprints) {
  testing::FlatViews views;
  const std::vector<DepthView> depth{views.add(0, 0, 100), views.add(20, 0, 100), views.add(1000, 0, 100)};
  const auto neighbours = overlappingViews(depth, 5);
  ASSERT_EQ(neighbours.size(), 3u);
  EXPECT_EQ(neighbours[0], std::vector<std::size_t>{1});
  EXPECT_EQ(neighbours[1], std::vector<std::size_t>{0});
  EXPECT_TRUE(neighbours[2].empty());
}

}  // namespace
}  // namespace aerial_lift
