#include "aerial_lift/fusion/semantic_fusion.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "flat_views.h"

namespace aerial_lift {
namespace {

TEST(ViewProjection, BackProjectionAndProjectionAreInverse) {
  testing::FlatViews views;
  const DepthView view = views.add(10, 20, 100);
  const Eigen::Vector3d ground = backProject(view, 7 * 40 + 31);
  EXPECT_NEAR(ground.z(), 0.0, 1e-4);  // rays are single precision
  Projection p;
  ASSERT_TRUE(projectVisible(view, ground, p));
  EXPECT_EQ(p.row, 7);
  EXPECT_EQ(p.column, 31);
  EXPECT_NEAR(p.z, 100.0, 1e-4);
  // A point 20 m above the ground is hidden behind nothing but is not where the depth says.
  EXPECT_FALSE(projectVisible(view, ground + Eigen::Vector3d(0, 0, 20), p));
}

TEST(SemanticFusion, FarLabelsDecideBuildingVersusGroundAndKeepSmallObjects) {
  const ClassTable classes = ClassTable::defaults();
  testing::FlatViews views;
  const DepthView near = views.add(0, 0, 100);
  Camera pinhole = Camera::pinhole(99, 40, 30, 30, 30, 20, 15);
  View far_view = farView(*near.view, 100.0, pinhole);
  EXPECT_NEAR(far_view.center.z(), 200.0, 1e-9);  // a nadir camera moves straight up
  CameraRays far_rays(pinhole);
  const DepthView far{&far_view, &far_rays, cv::Mat1f(30, 40, 200.0f)};

  // The near view calls a large roof ground and sees a car; the far view sees the roof.
  cv::Mat1b labels(30, 40, static_cast<uchar>(classes.ground()));
  labels(cv::Rect(18, 12, 2, 2)).setTo(classes.car());
  cv::Mat1b far_labels(30, 40, static_cast<uchar>(classes.ground()));
  far_labels(cv::Rect(15, 10, 10, 10)).setTo(classes.building());  // the centre quarter of the far view
  const cv::Mat1b fused = fuseWithFarLabels(labels, near, far_labels, far, classes);
  EXPECT_EQ(fused(15, 20), classes.building()) << "roof fixed by the far view";
  EXPECT_EQ(fused(0, 0), classes.ground());
  EXPECT_EQ(fused(12, 18), classes.car()) << "small objects stay as labelled";
  // Pixels whose far counterpart is hidden (far depth disagrees) keep their label.
  cv::Mat1f occluded = far.depth.clone();
  occluded.setTo(150.0f);
  const cv::Mat1b kept = fuseWithFarLabels(labels, near, far_labels, {&far_view, &far_rays, occluded}, classes);
  EXPECT_EQ(kept(15, 20), classes.ground());
}

TEST(SemanticFusion, SamMasksReplaceCarAndTreeMasksTheyOverlap) {
  const ClassTable classes = ClassTable::defaults();
  cv::Mat1b labels(20, 20, static_cast<uchar>(classes.ground()));
  labels(cv::Rect(5, 5, 4, 3)).setTo(classes.car());    // a car drawn too small
  labels(cv::Rect(14, 14, 3, 3)).setTo(classes.tree());  // a tree no SAM mask matches
  cv::Mat1w ids(20, 20, static_cast<unsigned short>(0));
  ids(cv::Rect(5, 5, 5, 3)).setTo(1);    // IoU 12/15 with the car
  ids(cv::Rect(0, 14, 4, 4)).setTo(2);   // far from the tree
  refineWithSamMasks(labels, samMasksFromIdMap(ids), classes, 0.5);
  EXPECT_EQ(cv::countNonZero(labels == classes.car()), 15);
  EXPECT_EQ(labels(6, 9), classes.car());
  EXPECT_EQ(cv::countNonZero(labels == classes.tree()), 9);
}

}  // namespace
}  // namespace aerial_lift
