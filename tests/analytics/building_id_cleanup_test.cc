#include "aerial_lift/analytics/building_id_cleanup.h"

#include <gtest/gtest.h>

#include <set>

namespace aerial_lift {
namespace {

// Points on a square grid (0.5 m) of `side` metres at (x, y), all with one class and id.
void addBlock(PointChunk& points, double x, double y, double side, std::uint8_t cls, std::uint32_t id) {
  for (double u = 0; u < side; u += 0.5)
    for (double v = 0; v < side; v += 0.5) {
      points.positions.emplace_back(x + u, y + v, 10.0);
      points.classes.push_back(cls);
      points.building_ids.push_back(id);
      points.confidences.push_back(255);
    }
}

TEST(BuildingIdCleanup, SplitsFarApartPiecesAndAttachesOrDropsFragments) {
  PointChunk points;
  addBlock(points, 0, 0, 10, 1, 5);      // building 5
  addBlock(points, 100, 0, 10, 1, 5);    // far away, also called 5: must become its own building
  addBlock(points, 10.5, 0, 2, 1, 8);    // a small fragment touching the first: joins it
  addBlock(points, 50, 50, 2, 1, 9);     // an isolated fragment: loses its id
  addBlock(points, 0, 20, 3, 2, 0);      // ground
  addBlock(points, 10.5, 5, 1, 1, 0);    // building points without id touching the first building
  const BuildingCleanupStatistics stats = cleanBuildingIds(points, 1, {});
  EXPECT_EQ(stats.buildings, 2);
  EXPECT_EQ(stats.pieces_split_off, 1);
  EXPECT_EQ(stats.fragments_dropped, 1);
  EXPECT_GE(stats.fragments_attached, 2);
  const std::uint32_t first = points.building_ids[0];
  const std::uint32_t second = points.building_ids[400];
  EXPECT_NE(first, 0u);
  EXPECT_NE(second, 0u);
  EXPECT_NE(first, second);
  EXPECT_EQ(points.building_ids[800], first) << "touching fragment attached";
  EXPECT_EQ(points.building_ids[816], 0u) << "isolated fragment dropped";
  EXPECT_EQ(points.building_ids[832], 0u) << "ground has no id";
  EXPECT_EQ(points.building_ids.back(), first);
}

}  // namespace
}  // namespace aerial_lift
