// Depth-map fusion on the tiny synthetic city: its simulated MVS depth fused into a cloud that lies
// on the true surface (the true depth maps, gt/depth), and a view whose depth is wrong is outvoted.

#include "aerial_lift/densify/depth_map_fusion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "aerial_lift/field/training_pixels.h"
#include "aerial_lift/scene/depth_map.h"
#include "aerial_lift/scene/scene.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

const fs::path& tinyScene() { return testing::tinySyntheticScene(5); }

// How far each point lies from the true surface: the smallest |depth - true depth| over the training
// views it projects into (gt/depth; a view where the point is hidden sees the surface in front of it).
std::vector<double> distancesToTruth(const Scene& scene, const std::vector<Eigen::Vector3d>& points) {
  std::vector<std::pair<const View*, cv::Mat1f>> truth;
  for (const View* view : scene.trainViews())
    truth.emplace_back(view, readColmapDepthMap(scene.root() / "gt" / "depth" / (view->name + ".geometric.bin")) *
                                 static_cast<float>(scene.metresPerModelUnit()));
  std::vector<double> distances;
  for (const Eigen::Vector3d& p : points) {
    double best = std::numeric_limits<double>::infinity();
    Projection projection;
    for (const auto& [view, depth] : truth)
      if (project(*view, p, projection) && depth(projection.row, projection.column) > 0)
        best = std::min(best, std::abs(projection.z - depth(projection.row, projection.column)));
    if (std::isfinite(best)) distances.push_back(best);
  }
  return distances;
}

double fractionAbove(const std::vector<double>& values, double limit) {
  return std::count_if(values.begin(), values.end(), [&](double v) { return v > limit; }) / double(values.size());
}

struct Inputs {
  std::vector<DepthView> views;
  std::vector<cv::Mat3b> photos;
};

Inputs mvsInputs(const Scene& scene, CameraRayCache& rays) {
  Inputs inputs;
  for (const View* view : scene.trainViews()) {
    inputs.views.push_back({view, &rays.get(*view->camera), scene.loadDepth(*view)});
    inputs.photos.push_back(scene.loadImage(*view));
  }
  return inputs;
}

TEST(DepthMapFusion, MvsDepthFusesOntoTheTrueSurface) {
  const Scene scene = Scene::open(tinyScene(), {false});
  CameraRayCache rays;
  const Inputs inputs = mvsInputs(scene, rays);
  DepthFusionStatistics statistics;
  const PointChunk cloud = fuseDepthMaps(inputs.views, inputs.photos, {}, &statistics);
  ASSERT_GT(cloud.size(), 10000u);
  EXPECT_EQ(statistics.kept, cloud.size());
  EXPECT_LT(statistics.consistent, statistics.back_projected);
  EXPECT_EQ(cloud.normals.size(), cloud.size());
  EXPECT_EQ(cloud.colors.size(), cloud.size());
  std::vector<double> distances = distancesToTruth(scene, cloud.positions);
  std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
  EXPECT_LT(distances[distances.size() / 2], 0.15);
  EXPECT_LT(fractionAbove(distances, 1.0), 0.01);
  // Thinned: no two points in one 0.15 m voxel.
  EXPECT_LT(cloud.size(), statistics.consistent);
  // Normals of the (mostly flat, level) city point up.
  std::size_t up = 0;
  for (const Eigen::Vector3f& n : cloud.normals) up += n.z() > 0.7f;
  EXPECT_GT(double(up) / cloud.size(), 0.6);
}

TEST(DepthMapFusion, AViewWithWrongDepthIsOutvoted) {
  const Scene scene = Scene::open(tinyScene(), {false});
  CameraRayCache rays;
  Inputs inputs = mvsInputs(scene, rays);
  inputs.views.front().depth *= 0.7f;  // everything this view sees floats 30 % nearer its camera
  DepthFusionOptions unchecked;
  unchecked.min_consistent = 0;
  const PointChunk raw = fuseDepthMaps(inputs.views, inputs.photos, unchecked);
  const PointChunk fused = fuseDepthMaps(inputs.views, inputs.photos);
  EXPECT_GT(fractionAbove(distancesToTruth(scene, raw.positions), 3.0), 0.02);
  EXPECT_LT(fractionAbove(distancesToTruth(scene, fused.positions), 3.0), 0.002);
}

}  // namespace
}  // namespace aerial_lift
