// A geometry-only render (the depth that fusion and grouping need) gives the same depth and
// opacity as a full render of a briefly trained field on the tiny synthetic city, and no colour.

#include <gtest/gtest.h>

#include "aerial_lift/field/field_renderer.h"
#include "aerial_lift/field/geometry_trainer.h"
#include "aerial_lift/scene/scene.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

TEST(FieldRenderer, GeometryOnlyRendersTheSameDepthWithoutColour) {
  const Scene scene = Scene::open(testing::tinySyntheticScene(1), {false});
  TrainedFields fields;
  fields.box = SceneBox::fromScene(scene);
  RadianceFieldConfig config;
  config.grid.log2_table_size = 14;
  config.appearance_dims = 0;
  GeometryTrainingConfig training;
  training.iterations = 40;
  training.samples_per_batch = 1 << 13;
  fields.marching = training.marching;
  fields.radiance = std::make_unique<RadianceField>(config, fields.box, 2);
  fields.occupancy = std::make_unique<OccupancyGrid>(training.occupancy, fields.box.extent(), training.marching.min_step);
  const TrainingPixels pixels(scene, scene.trainViews(), {});
  GeometryTrainer trainer(pixels, fields.box, *fields.radiance, *fields.occupancy, training, 2);
  for (int i = 0; i < training.iterations; ++i) trainer.step();

  const FieldRenderer renderer(fields);
  const View& view = *scene.trainViews().front();
  const RenderedView full = renderer.render(view);
  const RenderedView geometry = renderer.render(view, RenderContent::kGeometryOnly);
  ASSERT_FALSE(full.rgb.empty());
  EXPECT_TRUE(geometry.rgb.empty());
  EXPECT_GT(cv::countNonZero(full.depth), 0) << "the trained field renders some surface";
  // The same samples and weights; the sums may round differently (a float's last bit at ~100 m).
  EXPECT_LT(cv::norm(full.depth, geometry.depth, cv::NORM_INF), 1e-4);
  EXPECT_LT(cv::norm(full.opacity, geometry.opacity, cv::NORM_INF), 1e-6);
}

}  // namespace
}  // namespace aerial_lift
