#include "aerial_lift/lift/building_point_subset.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "aerial_lift/analytics/building_id_cleanup.h"
#include "aerial_lift/pointcloud/memory_point_source.h"

namespace aerial_lift {
namespace {

constexpr std::uint8_t kGround = 2, kBuilding = 1;

// Points on a square grid (0.5 m) of `side` metres at (x, y), all with one class and id.
void addSquare(PointChunk& points, double x, double y, double side, std::uint8_t cls, std::uint32_t id) {
  for (double u = 0; u < side; u += 0.5)
    for (double v = 0; v < side; v += 0.5) {
      points.positions.emplace_back(x + u, y + v, 10.0);
      points.classes.push_back(cls);
      points.building_ids.push_back(id);
      points.confidences.push_back(200);
    }
}

// Buildings that the clean-up splits, fragments it attaches or drops, building points without an
// id and ground points that carry one, in a shuffled order so that every chunk holds some of each.
PointChunk labelledCity() {
  PointChunk points;
  addSquare(points, 0, 0, 10, kBuilding, 5);
  addSquare(points, 100, 0, 10, kBuilding, 5);  // far from the other 5: split off
  addSquare(points, 10.5, 0, 2, kBuilding, 8);  // touches the first: attached
  addSquare(points, 50, 50, 2, kBuilding, 9);   // alone: dropped
  addSquare(points, 10.5, 5, 1, kBuilding, 0);  // without an id, touching the first
  addSquare(points, 30, 0, 8, kBuilding, 3);
  addSquare(points, 0, 20, 12, kGround, 4);     // ground with a stray id
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  PointChunk shuffled;
  for (std::size_t i : order) shuffled.append(points.slice(i, i + 1));
  return shuffled;
}

// The ids decided on the building points alone, as the streamed query decides them, are the ids
// the clean-up gives the whole cloud held at once.
TEST(BuildingPointSubset, IdsDecidedOnTheSubsetAreTheWholeCloudsIds) {
  const PointChunk city = labelledCity();
  PointChunk whole = city;
  const BuildingCleanupStatistics expected = cleanBuildingIds(whole, kBuilding, {});
  ASSERT_EQ(expected.buildings, 3);

  BuildingPointSubset subset(kBuilding);
  MemoryPointSource first_pass(city);
  PointChunk chunk;
  for (std::uint64_t first = 0; first_pass.read(97, chunk); first += chunk.size()) subset.collect(chunk, first);
  EXPECT_LT(subset.points().size(), city.size());
  const BuildingCleanupStatistics streamed = cleanBuildingIds(subset.points(), kBuilding, {});
  EXPECT_EQ(streamed.buildings, expected.buildings);
  EXPECT_EQ(streamed.pieces_split_off, expected.pieces_split_off);
  EXPECT_EQ(streamed.fragments_attached, expected.fragments_attached);
  EXPECT_EQ(streamed.fragments_dropped, expected.fragments_dropped);

  MemoryPointSource second_pass(city);
  std::vector<std::uint32_t> ids;
  for (std::uint64_t first = 0; second_pass.read(61, chunk); first += chunk.size()) {
    subset.applyTo(chunk, first);
    ids.insert(ids.end(), chunk.building_ids.begin(), chunk.building_ids.end());
  }
  EXPECT_EQ(ids, whole.building_ids);
}

}  // namespace
}  // namespace aerial_lift
