#include "aerial_lift/fusion/small_object_vote.h"

#include <gtest/gtest.h>

#include "flat_views.h"

namespace aerial_lift {
namespace {

// Three nadir views of flat ground from 30 m (1 m a pixel), the second and third shifted by 2 m
// and 4 m in x: a ground point at pixel (c, r) of the first is at column c - 2 (c - 4) in them.
struct ThreeViews {
  testing::FlatViews flat;
  DepthView own = flat.add(0, 0, 30), second = flat.add(2, 0, 30), third = flat.add(4, 0, 30);
  ClassTable classes = ClassTable::defaults();
  cv::Mat1b ground = cv::Mat1b(30, 40, static_cast<uchar>(classes.ground()));
  cv::Mat1b second_labels = ground.clone(), third_labels = ground.clone();
  std::vector<VotingView> voters{{second, &second_labels}, {third, &third_labels}};
};

TEST(SmallObjectVote, AMaskTheOtherViewsCallACarBecomesACarWhole) {
  ThreeViews s;
  // The car at columns 10-14, rows 10-11 of the first view: missed there, seen by the others.
  s.second_labels(cv::Rect(8, 10, 5, 2)).setTo(s.classes.car());
  s.third_labels(cv::Rect(6, 10, 5, 2)).setTo(s.classes.car());
  cv::Mat1w ids(30, 40, static_cast<unsigned short>(0));
  ids(cv::Rect(10, 10, 5, 2)).setTo(1);
  ids(cv::Rect(20, 10, 5, 2)).setTo(2);  // a car-sized mask no view calls a car
  const cv::Mat1b voted =
      voteSmallObjects(s.ground, samMasksFromIdMap(ids), s.own, s.voters, s.classes, SmallObjectVoteOptions{});
  EXPECT_EQ(cv::countNonZero(voted(cv::Rect(10, 10, 5, 2)) == s.classes.car()), 10);
  EXPECT_EQ(cv::countNonZero(voted == s.classes.car()), 10);
}

TEST(SmallObjectVote, AMaskLargerThanACarStaysWhatItWas) {
  ThreeViews s;
  // A 7 x 7 m car park that every view calls car: 49 m^2, above the 40 m^2 a car may cover.
  const cv::Rect park(10, 10, 7, 7);
  s.second_labels(park - cv::Point(2, 0)).setTo(s.classes.car());
  s.third_labels(park - cv::Point(4, 0)).setTo(s.classes.car());
  cv::Mat1w ids(30, 40, static_cast<unsigned short>(0));
  ids(park).setTo(1);
  SmallObjectVoteOptions options;
  EXPECT_EQ(cv::countNonZero(voteSmallObjects(s.ground, samMasksFromIdMap(ids), s.own, s.voters, s.classes, options) ==
                             s.classes.car()),
            0);
  options.max_car_area_m2 = 60;
  EXPECT_EQ(cv::countNonZero(voteSmallObjects(s.ground, samMasksFromIdMap(ids), s.own, s.voters, s.classes, options) ==
                             s.classes.car()),
            49);
}

TEST(SmallObjectVote, ATreePixelNoOtherViewConfirmsTakesTheirClass) {
  ThreeViews s;
  cv::Mat1b own = s.ground.clone();
  own(cv::Rect(10, 10, 4, 4)).setTo(s.classes.tree());  // the crown, in every view
  own(cv::Rect(14, 10, 1, 4)).setTo(s.classes.tree());  // grown by a column in this view only
  s.second_labels(cv::Rect(8, 10, 4, 4)).setTo(s.classes.tree());
  s.third_labels(cv::Rect(6, 10, 4, 4)).setTo(s.classes.tree());
  const cv::Mat1w no_masks(30, 40, static_cast<unsigned short>(0));
  const cv::Mat1b voted =
      voteSmallObjects(own, samMasksFromIdMap(no_masks), s.own, s.voters, s.classes, SmallObjectVoteOptions{});
  EXPECT_EQ(cv::countNonZero(voted == s.classes.tree()), 16);
  EXPECT_EQ(voted(12, 14), s.classes.ground());
  EXPECT_EQ(voted(12, 13), s.classes.tree());
}

}  // namespace
}  // namespace aerial_lift
