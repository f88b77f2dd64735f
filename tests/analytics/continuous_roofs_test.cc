// Building ids that follow roof continuity: two touching roofs of different heights carried by one
// id become two, a gable roof and a small rooftop structure stay with their id; the two slopes of a
// gable roof carried by two ids are joined, while touching roofs at a step, and ids that only
// touch at a corner, stay apart.

#include "aerial_lift/analytics/continuous_roofs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>

namespace aerial_lift {
namespace {

// Points every 0.4 m over [x0, x1) x [y0, y1) at height z(x, y), with one id.
void addRoof(PointChunk& points, double x0, double x1, double y0, double y1, std::uint32_t id,
             const std::function<double(double, double)>& z) {
  for (double x = x0; x < x1; x += 0.4)
    for (double y = y0; y < y1; y += 0.4) {
      points.positions.emplace_back(x, y, z(x, y));
      points.classes.push_back(1);
      points.building_ids.push_back(id);
    }
}

TEST(ContinuousRoofs, GableSlopesJoinStepsAndCornersStayApart) {
  PointChunk points;
  // A gable roof along y with its ridge at x = 10 (10 m up), 30 degree slopes, one id per slope.
  const auto gable = [](double x, double) { return 10.0 - std::abs(x - 10.0) * std::tan(M_PI / 6); };
  addRoof(points, 4, 10, 0, 12, 1, gable);
  addRoof(points, 10, 16, 0, 12, 2, gable);
  // Flat roofs touching along x = 30: 8 m and 12 m high (a step of 4 m).
  addRoof(points, 20, 30, 0, 12, 3, [](double, double) { return 8.0; });
  addRoof(points, 30, 40, 0, 12, 4, [](double, double) { return 12.0; });
  // Two flat roofs at one height meeting only at a corner (1 m of contact).
  addRoof(points, 50, 60, 0, 10, 5, [](double, double) { return 6.0; });
  addRoof(points, 60, 70, 10, 20, 6, [](double, double) { return 6.0; });
  // Building points without an id stay without one.
  addRoof(points, 80, 82, 0, 2, 0, [](double, double) { return 5.0; });
  EXPECT_EQ(joinContinuousRoofs(points, {}), 1);
  auto idAt = [&](double x, double y) {
    for (std::size_t i = 0; i < points.size(); ++i)
      if (std::abs(points.positions[i].x() - x) < 0.25 && std::abs(points.positions[i].y() - y) < 0.25)
        return points.building_ids[i];
    return std::uint32_t{999};
  };
  EXPECT_EQ(idAt(5, 5), 1u);
  EXPECT_EQ(idAt(15, 5), 1u) << "the east slope joined the west slope's id";
  EXPECT_EQ(idAt(25, 5), 3u);
  EXPECT_EQ(idAt(35, 5), 4u) << "a 4 m step: two buildings";
  EXPECT_EQ(idAt(55, 5), 5u);
  EXPECT_EQ(idAt(65, 15), 6u) << "a corner is no border";
  EXPECT_EQ(idAt(81, 1), 0u);
}

TEST(ContinuousRoofs, AnIdIsSplitWhereItsRoofStepsButNotAlongASlopeOrAtASmallStructure) {
  PointChunk points;
  // Id 1: terrace houses 8 m and 12 m high, touching along x = 10.
  addRoof(points, 0, 10, 0, 12, 1, [](double, double) { return 8.0; });
  addRoof(points, 10, 20, 0, 12, 1, [](double, double) { return 12.0; });
  // Id 2: a gable roof (35 degree slopes) with a 2 x 2 m structure 3 m above the roof on it.
  addRoof(points, 40, 52, 0, 12, 2, [](double x, double y) {
    const double roof = 10.0 - std::abs(x - 46.0) * std::tan(35 * M_PI / 180);
    return x >= 42 && x < 44 && y >= 4 && y < 6 ? roof + 3.0 : roof;
  });
  EXPECT_EQ(splitRoofsAtSteps(points, {}), 1);
  std::set<std::uint32_t> terrace, gable;
  for (std::size_t i = 0; i < points.size(); ++i) (points.positions[i].x() < 30 ? terrace : gable).insert(points.building_ids[i]);
  EXPECT_EQ(terrace.size(), 2u) << "the 4 m step splits the terrace id";
  EXPECT_EQ(gable, std::set<std::uint32_t>{2}) << "slopes and a small structure keep the id";
  EXPECT_EQ(terrace.count(0), 0u);
}

}  // namespace
}  // namespace aerial_lift
