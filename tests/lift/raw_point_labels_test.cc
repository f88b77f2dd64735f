// rawPointLabels on the tiny synthetic city: the votes of the noisy 2-D labels agree with the true
// class of most dense points (gt/points.ply, in dense.ply's order) and give every class; a point
// that no photo sees stays unlabelled.
#include "aerial_lift/lift/raw_point_labels.h"

#include <gtest/gtest.h>

#include <set>

#include "aerial_lift/pointcloud/memory_point_source.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/scene/scene.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

TEST(RawPointLabels, TheNoisyLabelsVoteTheTrueClassOfMostPoints) {
  const Scene scene = Scene::open(testing::tinySyntheticScene(1), {false});
  PointChunk dense = readAllPoints(*scene.openDensePoints());
  PlyReader truth_file(testing::tinySyntheticScene(1) / "gt" / "points.ply");
  const PointChunk truth = readAllPoints(truth_file);
  ASSERT_EQ(truth.size(), dense.size());

  dense.positions.push_back(Eigen::Vector3d(0.0, 0.0, -5000.0));  // under the ground: no photo sees it
  dense.normals.push_back(Eigen::Vector3f::UnitZ());
  if (!dense.colors.empty()) dense.colors.push_back({0, 0, 0});
  MemoryPointSource points(dense);
  const std::vector<std::uint8_t> raw = rawPointLabels(scene, points);
  ASSERT_EQ(raw.size(), dense.size());
  EXPECT_EQ(raw.back(), 0);

  std::size_t agree = 0, labelled = 0;
  std::set<int> classes;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (raw[i] == 0) continue;
    ++labelled;
    agree += raw[i] == truth.classes[i];
    classes.insert(raw[i]);
  }
  EXPECT_GT(labelled, truth.size() * 9 / 10);
  EXPECT_GT(static_cast<double>(agree) / static_cast<double>(labelled), 0.75);
  EXPECT_EQ(classes, (std::set<int>{scene.classes().building(), scene.classes().ground(), scene.classes().car(),
                                    scene.classes().tree()}));
}

}  // namespace
}  // namespace aerial_lift
