// Seam joining on a constructed case: two blocks side by side (cores x < 50 and x >= 50, margins
// of 10 m), each labelling the points of its box with its own building ids as a block's instance
// field would, errors near its edges included. A building the seam cuts becomes one building; the
// buildings of one block keep their own ids; two buildings on either side of the seam that one
// block merges in its margin stay two; every point takes its core block's class. The count of true
// buildings that seams split sees a split across the seam and tells it from one elsewhere. The
// block labels file survives its round trip and a damaged one is a clear error.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "aerial_lift/blocks/block_labels.h"
#include "aerial_lift/blocks/seam_join.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/eval/seam_splits.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

constexpr std::uint8_t kGround = 2, kBuilding = 1;

BlockPlan twoBlocks() {
  BlockPlan plan;
  plan.field_box.min = {0, 0, 0};
  plan.field_box.max = {100, 40, 30};
  plan.columns = 2, plan.rows = 1, plan.margin = 10;
  for (int id = 0; id < 2; ++id) {
    Block block;
    block.id = id, block.column = id;
    block.core = plan.field_box;
    block.core.min.x() = 50.0 * id;
    block.core.max.x() = 50.0 * (id + 1);
    block.box = block.core;
    block.box.min.x() = std::max(0.0, block.core.min.x() - 10);
    block.box.max.x() = std::min(100.0, block.core.max.x() + 10);
    plan.blocks.push_back(block);
  }
  return plan;
}

// The scene: ground everywhere, and buildings (true id, x range) on a 1 m grid.
struct Building {
  int truth;
  double x0, x1;
};
const std::vector<Building> kBuildings = {
    {1, 5, 20},      // in block 0 only
    {2, 30, 72},     // across the seam, well into both margins
    {3, 80, 95},     // in block 1 only
    {4, 52, 58},     // in block 1's core, inside block 0's margin
    {5, 44.5, 49.5}, // these two touch the seam on either side:
    {6, 50.5, 56.5}, // block 0 sees them as one building in its margin
};

struct Cloud {
  std::vector<Eigen::Vector3d> positions;
  std::vector<int> truth;  // 0 = ground
};

Cloud makeCloud() {
  Cloud cloud;
  for (double x = 0.5; x < 100; x += 1.0)
    for (double y = 0.5; y < 40; y += 1.0) {
      int truth = 0;
      for (const Building& b : kBuildings)
        if (x >= b.x0 && x < b.x1 && y >= 10 && y < 30) truth = b.truth;
      cloud.positions.emplace_back(x, y, truth ? 12.0 : 0.5);
      cloud.truth.push_back(truth);
    }
  return cloud;
}

// A block's labels: its own ids (true id * 10 + block, so that they differ between blocks), block 0
// merging buildings 5 and 6 in its margin.
BlockLabels labelsOf(const BlockPlan& plan, int block, const Cloud& cloud) {
  BlockLabels labels;
  const SceneBox& box = plan.blocks[block].box;
  for (std::size_t i = 0; i < cloud.positions.size(); ++i) {
    const Eigen::Vector3d& p = cloud.positions[i];
    if (p.x() < box.min.x() || p.x() > box.max.x()) continue;
    int truth = cloud.truth[i];
    if (block == 0 && truth == 6) truth = 5;
    labels.indices.push_back(i);
    labels.classes.push_back(truth ? kBuilding : kGround);
    labels.building_ids.push_back(truth ? static_cast<std::uint32_t>(truth * 10 + block) : 0);
    labels.confidences.push_back(static_cast<std::uint8_t>(200 + block));
  }
  return labels;
}

TEST(SeamJoin, ABuildingTheSeamCutsIsOneAndNeighboursStayApart) {
  const BlockPlan plan = twoBlocks();
  const Cloud cloud = makeCloud();
  const JoinedLabels joined = joinBlockLabels(plan, {labelsOf(plan, 0, cloud), labelsOf(plan, 1, cloud)}, cloud.positions);
  ASSERT_EQ(joined.building_ids.size(), cloud.positions.size());

  std::map<int, std::set<std::uint32_t>> ids_of_truth;
  std::map<std::uint32_t, std::set<int>> truths_of_id;
  for (std::size_t i = 0; i < cloud.positions.size(); ++i) {
    const bool core0 = cloud.positions[i].x() < 50;
    EXPECT_EQ(joined.classes[i], cloud.truth[i] ? kBuilding : kGround);
    EXPECT_EQ(joined.confidences[i], core0 ? 200 : 201) << "the core block's labels";
    if (cloud.truth[i] == 0) {
      EXPECT_EQ(joined.building_ids[i], 0u);
      continue;
    }
    ids_of_truth[cloud.truth[i]].insert(joined.building_ids[i]);
    truths_of_id[joined.building_ids[i]].insert(cloud.truth[i]);
  }
  for (const Building& b : kBuildings) EXPECT_EQ(ids_of_truth[b.truth].size(), 1u) << "building " << b.truth << " has one id";
  for (const auto& [id, truths] : truths_of_id) EXPECT_EQ(truths.size(), 1u) << "id " << id << " is one building";
  EXPECT_EQ(joined.statistics.buildings, kBuildings.size());
  EXPECT_EQ(joined.statistics.matches, 1u) << "only building 2 crosses the seam";
  std::set<std::uint32_t> numbers;
  for (const auto& [truth, ids] : ids_of_truth) numbers.insert(*ids.begin());
  EXPECT_EQ(*numbers.begin(), 1u);
  EXPECT_EQ(*numbers.rbegin(), kBuildings.size()) << "numbered 1..n";
}

TEST(SeamJoin, ABlockThatDisagreesInItsMarginDoesNotJoin) {
  // Block 1 calls building 2's part in block 0's core ground: block 0's piece is not its building.
  const BlockPlan plan = twoBlocks();
  const Cloud cloud = makeCloud();
  BlockLabels right = labelsOf(plan, 1, cloud);
  for (std::size_t k = 0; k < right.size(); ++k)
    if (cloud.positions[right.indices[k]].x() < 50 && right.building_ids[k] == 21)
      right.classes[k] = kGround, right.building_ids[k] = 0;
  const JoinedLabels joined = joinBlockLabels(plan, {labelsOf(plan, 0, cloud), right}, cloud.positions);
  std::set<std::uint32_t> ids;
  for (std::size_t i = 0; i < cloud.positions.size(); ++i)
    if (cloud.truth[i] == 2) ids.insert(joined.building_ids[i]);
  EXPECT_EQ(ids.size(), 2u);
  EXPECT_EQ(joined.statistics.matches, 0u);
}

TEST(SeamSplits, CountsTheTrueBuildingsASeamCutsInTwo) {
  const BlockPlan plan = twoBlocks();
  const Cloud cloud = makeCloud();
  SeamSplitCounter counter(plan);
  for (std::size_t i = 0; i < cloud.positions.size(); ++i) {
    const int truth = cloud.truth[i];
    if (truth == 0) continue;
    const double x = cloud.positions[i].x();
    // Building 2 keeps one id on each side of the seam; building 1 (no seam) is split by x too.
    const std::uint32_t predicted = truth == 2 ? (x < 50 ? 20 : 21) : truth == 1 ? (x < 12 ? 10 : 11) : truth;
    counter.add(x, cloud.positions[i].y(), static_cast<std::uint32_t>(truth), predicted);
  }
  const nlohmann::json figures = counter.figures();
  EXPECT_EQ(figures["true_buildings_across_seams"], 1) << "only building 2 has points in both cores";
  EXPECT_EQ(figures["true_buildings_elsewhere"], 5);
  EXPECT_EQ(figures["split_across_seams"], 1);
  EXPECT_EQ(figures["split_building_ids"], std::vector<std::uint32_t>{2});
  EXPECT_EQ(figures["split_elsewhere"], 1);
}

TEST(BlockLabels, RoundTripAndDamage) {
  testing::TempDir dir;
  const BlockPlan plan = twoBlocks();
  const BlockLabels labels = labelsOf(plan, 1, makeCloud());
  const auto path = dir / "labels.bin";
  writeBlockLabels(path, labels);
  const BlockLabels read = readBlockLabels(path);
  EXPECT_EQ(read.indices, labels.indices);
  EXPECT_EQ(read.classes, labels.classes);
  EXPECT_EQ(read.building_ids, labels.building_ids);
  EXPECT_EQ(read.confidences, labels.confidences);

  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 3);
  try {
    readBlockLabels(path);
    FAIL() << "a truncated file was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aerial_lift
