#include <gtest/gtest.h>

#include "aerial_lift/analytics/building_analysis.h"
#include "aerial_lift/analytics/mesh_validation.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/scene/scene.h"
#include "synthetic_city.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

// End to end on the tiny synthetic city with its true labels: footprints and heights against
// gt/buildings.geojson.
TEST(SyntheticCity, TinyPresetWithTrueLabels) {
  const testing::TempDir dir;
  const auto scene_path = dir / "tiny";
  const auto result = testing::runAerialLift({"--quiet", "synth", "--preset", "tiny", "--seed", "1", "--out", scene_path.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;

  const Scene scene = Scene::open(scene_path, {false});
  const PointChunk points = testing::truthLabelledPoints(scene_path);
  Progress::setQuiet(true);
  const BuildingInventory inventory = analyseBuildings(points, scene.classes(), scene.georeference());
  const auto truth = testing::truthBuildings(scene_path, scene.georeference());
  const testing::CityFigures figures = testing::compareWithTruth(inventory, truth);
  std::cout << "[tiny, true labels] " << testing::describe(figures) << "\n";

  ASSERT_GE(figures.compared, 3u);
  EXPECT_EQ(figures.found, figures.compared);
  EXPECT_GE(figures.median_iou, 0.9);
  EXPECT_LE(figures.median_height_error, 0.5);
  for (const Building& b : inventory.buildings) {
    EXPECT_TRUE(checkMesh(b.lod12).valid) << "building " << b.id;
    if (b.lod22) {
      EXPECT_TRUE(checkMesh(*b.lod22).valid) << "building " << b.id;
    }
  }
}

}  // namespace
}  // namespace aerial_lift
