#include "aerial_lift/scene/camera.h"

#include <gtest/gtest.h>

namespace aerial_lift {
namespace {

TEST(CameraModel, NamesIdsAndParameterCountsFollowColmap) {
  EXPECT_EQ(cameraModelName(CameraModel::SimpleRadial), "SIMPLE_RADIAL");
  EXPECT_EQ(*cameraModelFromName("OPENCV"), CameraModel::OpenCV);
  EXPECT_EQ(*cameraModelFromId(3), CameraModel::Radial);
  EXPECT_FALSE(cameraModelFromName("FULL_OPENCV"));
  EXPECT_TRUE(isKnownColmapModelName("FULL_OPENCV"));
  EXPECT_FALSE(isKnownColmapModelName("BANANA"));
  EXPECT_EQ(cameraModelParamCount(CameraModel::SimplePinhole), 3);
  EXPECT_EQ(cameraModelParamCount(CameraModel::OpenCV), 8);
}

TEST(Camera, PinholeMapsPixelsToNormalisedCoordinates) {
  const Camera camera = Camera::pinhole(1, 640, 480, 500, 400, 320, 240);
  const Eigen::Vector2d xy = camera.pixelToNormalized({820, 640});
  EXPECT_NEAR(xy.x(), 1.0, 1e-12);
  EXPECT_NEAR(xy.y(), 1.0, 1e-12);
  EXPECT_FALSE(camera.hasDistortion());
}

TEST(Camera, DistortionIsAppliedAndInvertedForEveryModel) {
  std::vector<Camera> cameras(3);
  cameras[0].model = CameraModel::SimpleRadial;
  cameras[0].params = {800, 320, 240, -0.12};
  cameras[1].model = CameraModel::Radial;
  cameras[1].params = {800, 320, 240, -0.1, 0.02};
  cameras[2].model = CameraModel::OpenCV;
  cameras[2].params = {800, 790, 320, 240, -0.1, 0.02, 0.001, -0.002};
  for (Camera& camera : cameras) {
    camera.width = 640;
    camera.height = 480;
    ASSERT_EQ(camera.validationError(), "");
    for (const Eigen::Vector2d& pixel : {Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(639.5, 10.0),
                                        Eigen::Vector2d(320, 240), Eigen::Vector2d(100, 470)}) {
      const Eigen::Vector2d xy = camera.pixelToNormalized(pixel);
      EXPECT_LT((camera.normalizedToPixel(xy) - pixel).norm(), 1e-6) << cameraModelName(camera.model);
    }
  }
  // SIMPLE_RADIAL by hand: u = 0.3, v = 0.4, r^2 = 0.25, factor 1 + k r^2 = 0.97.
  const Eigen::Vector2d pixel = cameras[0].normalizedToPixel({0.3, 0.4});
  EXPECT_NEAR(pixel.x(), 800 * 0.3 * 0.97 + 320, 1e-9);
  EXPECT_NEAR(pixel.y(), 800 * 0.4 * 0.97 + 240, 1e-9);
}

TEST(Camera, ValidationCatchesBadParameters) {
  Camera camera = Camera::pinhole(4, 640, 480, 500, 500, 320, 240);
  camera.params.pop_back();
  EXPECT_NE(camera.validationError().find("has 3 parameters, expected 4"), std::string::npos);
  camera = Camera::pinhole(4, 640, 480, -1, 500, 320, 240);
  EXPECT_NE(camera.validationError().find("non-positive focal"), std::string::npos);
  camera = Camera::pinhole(4, 0, 480, 500, 500, 320, 240);
  EXPECT_NE(camera.validationError().find("size 0x480"), std::string::npos);
}

}  // namespace
}  // namespace aerial_lift
