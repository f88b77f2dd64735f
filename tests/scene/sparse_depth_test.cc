// The sparse depth prior on the tiny synthetic city, against its true depth maps (gt/depth).

#include "aerial_lift/scene/sparse_depth.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "aerial_lift/scene/depth_map.h"
#include "aerial_lift/scene/scene.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

const fs::path& tinyScene() { return testing::tinySyntheticScene(4); }

cv::Mat1f trueDepth(const Scene& scene, const View& view) {
  return readColmapDepthMap(scene.root() / "gt" / "depth" / (view.name + ".geometric.bin")) *
         static_cast<float>(scene.metresPerModelUnit());
}

double median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

TEST(SparseDepth, TheSfmPointsAViewSeesLieOnItsTrueSurface) {
  const Scene scene = Scene::open(tinyScene(), {false});
  std::size_t total = 0;
  for (const View* view : scene.trainViews()) {
    const std::vector<SparseDepthSample> samples = sparseDepthSamples(scene, *view);
    const cv::Mat1f truth = trueDepth(scene, *view);
    std::vector<double> relative;
    for (const SparseDepthSample& s : samples) {
      ASSERT_GE(s.pixel, 0);
      ASSERT_LT(s.pixel, view->width() * view->height());
      EXPECT_GT(s.weight, 0.0f);
      EXPECT_LE(s.weight, 1.0f);
      const float z = truth(s.pixel / view->width(), s.pixel % view->width());
      if (z > 0) relative.push_back(std::abs(s.depth_z - z) / z);
    }
    ASSERT_GT(relative.size(), 50u) << view->name;
    EXPECT_LT(median(relative), 0.01) << view->name;
    EXPECT_TRUE(std::is_sorted(samples.begin(), samples.end(), [](const auto& a, const auto& b) { return a.pixel < b.pixel; }));
    total += samples.size();
  }
  EXPECT_GT(total, 1000u);
}

TEST(SparseDepth, TheGuideCoversTheWholeNadirViewNearTheSurface) {
  const Scene scene = Scene::open(tinyScene(), {false});
  // A nadir view, as a survey's: its depth changes slowly across the photo (an oblique view's
  // depth runs from near to the horizon, faster than a cell of the guide can follow).
  const View* nadir = nullptr;
  for (const View* v : scene.trainViews())
    if ((v->rotation.transpose() * Eigen::Vector3d::UnitZ()).z() < -0.95) nadir = v;
  ASSERT_NE(nadir, nullptr);
  const View& view = *nadir;
  const std::vector<SparseDepthSample> samples = sparseDepthSamples(scene, view);
  const cv::Mat1f guide = sparseDepthGuide(samples, view.width(), view.height());
  ASSERT_EQ(guide.cols, view.width());
  EXPECT_EQ(cv::countNonZero(guide > 0), view.width() * view.height());
  // Within the band the marcher samples densely (5 m) over most of the photo (the tiny city's tall
  // buildings fill much of its 160x120 nadir photos: a survey's photos fare better).
  const cv::Mat1f truth = trueDepth(scene, view);
  std::vector<double> errors;
  for (int r = 0; r < view.height(); ++r)
    for (int c = 0; c < view.width(); ++c)
      if (truth(r, c) > 0) errors.push_back(std::abs(guide(r, c) - truth(r, c)));
  const double near = std::count_if(errors.begin(), errors.end(), [](double e) { return e < 5.0; }) / double(errors.size());
  EXPECT_GT(near, 0.65) << samples.size() << " samples, " << view.name;
  EXPECT_LT(median(errors), 3.0);
  EXPECT_EQ(cv::countNonZero(sparseDepthGuide({}, 16, 8)), 0);
}

}  // namespace
}  // namespace aerial_lift
