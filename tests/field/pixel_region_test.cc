// A block's share of a photo on the tiny city: with the field box cut in half, every pixel of a
// photo whose MVS depth point lies in the box belongs to exactly one half, each half keeps some pixels, and a kept pixel's depth point lies in its half; a pixel
// without depth is kept where its ray crosses the half.

#include <gtest/gtest.h>

#include "aerial_lift/field/pixel_region.h"
#include "aerial_lift/field/scene_box.h"
#include "aerial_lift/field/training_pixels.h"
#include "aerial_lift/scene/scene.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

TEST(PixelRegion, TwoHalvesOfTheBoxShareEveryPhotoBetweenThem) {
  const Scene scene = Scene::open(testing::tinySyntheticScene(1), {false});
  const SceneBox field = SceneBox::fromScene(scene);
  SceneBox west = field, east = field;
  west.max.x() = east.min.x() = 0.5 * (field.min.x() + field.max.x());
  const View& view = *scene.trainViews().front();
  const cv::Mat1f depth = scene.loadDepth(view);
  ASSERT_FALSE(depth.empty());
  const cv::Mat1b in_west = pixelsInRegion(scene, view, west), in_east = pixelsInRegion(scene, view, east);
  ASSERT_EQ(in_west.size(), depth.size());
  const CameraRays rays(*view.camera);
  int west_pixels = 0, east_pixels = 0, outside = 0;
  for (int r = 0; r < depth.rows; ++r)
    for (int c = 0; c < depth.cols; ++c) {
      west_pixels += in_west(r, c) != 0, east_pixels += in_east(r, c) != 0;
      if (depth(r, c) <= 0) continue;
      const Eigen::Vector3f& d = rays.direction(r * depth.cols + c);
      const Eigen::Vector3d point = view.center + view.rotation.transpose() * (d.cast<double>() * (depth(r, c) / d.z()));
      const bool inside_field = (point.array() >= field.min.array()).all() && (point.array() <= field.max.array()).all();
      if (!inside_field) {
        ++outside;
        EXPECT_FALSE(in_west(r, c) || in_east(r, c));
        continue;
      }
      EXPECT_EQ((in_west(r, c) != 0) + (in_east(r, c) != 0), 1) << "pixel " << r << "," << c;
      if (in_west(r, c)) {
        EXPECT_LE(point.x(), west.max.x());
      }
      if (in_east(r, c)) {
        EXPECT_GE(point.x(), east.min.x());
      }
    }
  EXPECT_GT(west_pixels, 0);
  EXPECT_GT(east_pixels, 0);
  EXPECT_LT(outside, depth.rows * depth.cols / 2);

  // Without depth: the ray test.
  const cv::Mat1b no_depth = pixelsInRegion(view, rays, cv::Mat1f(), field);
  EXPECT_EQ(cv::countNonZero(no_depth), depth.rows * depth.cols) << "every ray of a photo crosses the field box";
}

}  // namespace
}  // namespace aerial_lift
