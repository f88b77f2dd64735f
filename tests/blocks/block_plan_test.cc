// The block plan on the tiny synthetic city: one block is the field box with every training photo;
// a grid's cores tile the box, its boxes are the cores grown by the margin, and a block lists a
// photo exactly when points of its box project into that photo (checked by projection, not by the
// rays the plan casts); the plan survives its JSON; `blocks` writes RUN/blocks.json.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "aerial_lift/blocks/block_plan.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/scene/scene.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

double groundArea(const SceneBox& box) { return box.extent().x() * box.extent().y(); }

std::vector<std::string> trainingPhotos(const Scene& scene) {
  std::vector<std::string> names;
  for (const View* view : scene.trainViews()) names.push_back(view->name);
  return names;
}

// Whether any of a grid of points filling the box lands inside the photo, in front of it.
bool projectsInto(const View& view, const SceneBox& box) {
  constexpr int kSteps = 12;
  for (int i = 0; i <= kSteps; ++i)
    for (int j = 0; j <= kSteps; ++j)
      for (int k = 0; k <= 4; ++k) {
        const Eigen::Vector3d t(double(i) / kSteps, double(j) / kSteps, k / 4.0);
        const Eigen::Vector3d camera = view.toCamera(box.min + t.cwiseProduct(box.extent()));
        if (camera.z() <= 0) continue;
        const Eigen::Vector2d pixel = view.camera->normalizedToPixel(camera.head<2>() / camera.z());
        if (pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() < view.width() && pixel.y() < view.height()) return true;
      }
  return false;
}

TEST(BlockPlan, OneBlockIsTheFieldBoxWithEveryTrainingPhoto) {
  const Scene scene = Scene::open(testing::tinySyntheticScene(1), {false});
  const SceneBox field = SceneBox::fromScene(scene);
  const BlockPlan plan = planBlocks(scene, field, {});
  ASSERT_EQ(plan.blocks.size(), 1u);
  EXPECT_EQ(plan.blocks[0].core.min, field.min);
  EXPECT_EQ(plan.blocks[0].core.max, field.max);
  EXPECT_EQ(plan.blocks[0].box.min, field.min);
  EXPECT_EQ(plan.blocks[0].box.max, field.max);
  EXPECT_EQ(plan.blocks[0].photos, trainingPhotos(scene));
}

TEST(BlockPlan, GridCoresTileTheBoxAndBlocksListThePhotosThatSeeThem) {
  const Scene scene = Scene::open(testing::tinySyntheticScene(1), {false});
  const SceneBox field = SceneBox::fromScene(scene);
  BlockPlanOptions options;
  options.block_size = field.extent().head<2>().maxCoeff() / 3.0;
  const BlockPlan plan = planBlocks(scene, field, options);
  ASSERT_GE(plan.blocks.size(), 4u);
  EXPECT_EQ(static_cast<int>(plan.blocks.size()), plan.columns * plan.rows);
  const double cell = std::min(field.extent().x() / plan.columns, field.extent().y() / plan.rows);
  EXPECT_NEAR(plan.margin, 0.1 * cell, 1e-9);

  double area = 0;
  std::set<std::string> listed;
  int photos_left_out = 0;
  for (const Block& block : plan.blocks) {
    area += groundArea(block.core);
    EXPECT_LE(block.core.extent().head<2>().maxCoeff(), options.block_size + 1e-6);
    for (int axis = 0; axis < 2; ++axis) {
      EXPECT_NEAR(block.box.min[axis], std::max(field.min[axis], block.core.min[axis] - plan.margin), 1e-9);
      EXPECT_NEAR(block.box.max[axis], std::min(field.max[axis], block.core.max[axis] + plan.margin), 1e-9);
    }
    EXPECT_EQ(block.box.min.z(), field.min.z());
    EXPECT_EQ(block.box.max.z(), field.max.z());
    const std::set<std::string> photos(block.photos.begin(), block.photos.end());
    for (const View* view : scene.trainViews()) {
      const bool in_plan = photos.count(view->name) > 0;
      EXPECT_EQ(in_plan, projectsInto(*view, block.box)) << view->name << " and block " << block.id;
      photos_left_out += !in_plan;
    }
    listed.insert(photos.begin(), photos.end());
  }
  EXPECT_NEAR(area, groundArea(field), 1e-6 * groundArea(field)) << "the cores tile the field box";
  EXPECT_EQ(listed.size(), scene.trainViews().size()) << "every training photo belongs to a block";
  EXPECT_GT(photos_left_out, 0) << "some photos see only some blocks";

  const BlockPlan read = BlockPlan::fromJson(plan.toJson());
  ASSERT_EQ(read.blocks.size(), plan.blocks.size());
  EXPECT_EQ(read.blocks.back().photos, plan.blocks.back().photos);
  EXPECT_EQ(read.blocks.back().box.max, plan.blocks.back().box.max);
  EXPECT_EQ(read.margin, plan.margin);
}

TEST(BlockPlan, APhotoLimitCutsFinerUntilItHolds) {
  const Scene scene = Scene::open(testing::tinySyntheticScene(1), {false});
  const SceneBox field = SceneBox::fromScene(scene);
  const std::size_t all = scene.trainViews().size();
  BlockPlanOptions options;
  options.max_photos = static_cast<int>(all) - 1;
  const BlockPlan plan = planBlocks(scene, field, options);
  EXPECT_GT(plan.blocks.size(), 1u);
  for (const Block& block : plan.blocks)
    if (std::find(plan.over_photo_limit.begin(), plan.over_photo_limit.end(), block.id) == plan.over_photo_limit.end()) {
      EXPECT_LE(static_cast<int>(block.photos.size()), options.max_photos) << "block " << block.id;
    }
  EXPECT_LT(plan.over_photo_limit.size(), plan.blocks.size());
}

TEST(BlocksCommand, WritesThePlanIntoTheRun) {
  testing::TempDir dir;
  const auto run = dir / "run";
  const testing::CommandResult result = testing::runAerialLift(
      {"--quiet", "blocks", testing::tinySyntheticScene(1).string(), "--run", run.string(), "--block-size", "40"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("blocks over"), std::string::npos) << result.out;
  const BlockPlan plan = BlockPlan::fromJson(readJsonFile(blockPlanPath(run)));
  EXPECT_GT(plan.blocks.size(), 1u);

  const auto other_run = dir / "other";
  const testing::CommandResult bad = testing::runAerialLift(
      {"--quiet", "blocks", testing::tinySyntheticScene(1).string(), "--run", other_run.string(), "--block-size", "-5"});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_EQ(testing::countLines(bad.err), 1) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(other_run)) << "nothing written on bad options";
}

}  // namespace
}  // namespace aerial_lift
