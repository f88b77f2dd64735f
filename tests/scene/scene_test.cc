#include "aerial_lift/scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/pointcloud/las_format.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/scene/class_table.h"
#include "aerial_lift/scene/sam_masks.h"
#include "aerial_lift/scene/segmenter_protocol.h"
#include "laz_test_records.h"
#include "scene_builder.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

TEST(Scene, OpensTheMiniSceneAndLoadsViewsOnDemand) {
  testing::TempDir dir;
  testing::writeMiniScene(dir.path());
  const Scene scene = Scene::open(dir.path());
  ASSERT_EQ(scene.views().size(), 3u);
  EXPECT_EQ(scene.testViews().size(), 1u);  // every 8th, starting with the first
  EXPECT_TRUE(scene.views()[0].test);
  EXPECT_EQ(scene.inventory().depth_maps, 3);
  EXPECT_EQ(scene.inventory().semantic_labels, 3);
  EXPECT_EQ(scene.inventory().sam_png, 1);
  EXPECT_EQ(scene.inventory().sam_json, 1);
  EXPECT_EQ(scene.inventory().dense_points, 200u);

  const View& view = scene.views()[1];
  EXPECT_EQ(scene.loadImage(view).size(), cv::Size(testing::kMiniWidth, testing::kMiniHeight));
  EXPECT_FLOAT_EQ(scene.loadDepth(view)(5, 5), 50.0f);
  EXPECT_EQ(scene.loadSemantic(view)(5, 5), 1);
  const SamMaskSet json_masks = scene.loadSamMasks(view);  // img_2 is the COCO-RLE view
  ASSERT_EQ(json_masks.masks.size(), 3u);
  EXPECT_EQ(json_masks.masks[0].area, 10 * 8 - 3 * 3);  // the building minus its nested rooftop mask
  EXPECT_FLOAT_EQ(json_masks.masks[0].score, 0.9f);
  EXPECT_TRUE(scene.loadSamMasks(scene.views()[2]).masks.empty());
}

TEST(Scene, ExposesPosesAndDepthInEnuMetres) {
  testing::TempDir dir;
  testing::writeMiniScene(dir.path());
  // Model in half-metres, rotated 90 degrees about up and shifted: every stage must see metres.
  writeJsonFile(dir / "geo.json",
                {{"origin", {{"lat", 22.5431}, {"lon", 113.9366}, {"height", 0.0}}},
                 {"model_to_enu",
                  {{"scale", 0.5},
                   {"rotation", {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}},
                   {"translation", {100, 200, 5}}}}});
  const Scene scene = Scene::open(dir.path());
  const View& view = scene.views()[1];  // img_2: model centre (10, 0, 50)
  EXPECT_TRUE(view.center.isApprox(Eigen::Vector3d(100, 205, 30), 1e-12)) << view.center.transpose();
  // The model point (10, 0, 0) lies 50 model units = 25 m below the camera.
  const Eigen::Vector3d ground = scene.georeference().modelToEnu({10, 0, 0});
  EXPECT_NEAR(view.toCamera(ground).z(), 25.0, 1e-9);
  EXPECT_FLOAT_EQ(scene.loadDepth(view)(0, 0), 25.0f);
  auto dense = scene.openDensePoints();
  PointChunk chunk;
  ASSERT_TRUE(dense->read(10, chunk));
  EXPECT_NEAR(chunk.positions[0].z(), 5.0, 1e-9);
  EXPECT_NEAR(chunk.normals[0].z(), 1.0f, 1e-6);
}

// A dense cloud delivered as LAZ is the scene's dense cloud as the PLY was.
TEST(Scene, ADenseLazCloudIsReadAsThePlyWas) {
  testing::TempDir dir;
  testing::writeMiniScene(dir.path());
  PlyReader ply(dir / "dense.ply");
  const PointChunk points = readAllPoints(ply);
  std::vector<std::uint8_t> records(points.size() * 20, 0);  // LAS point format 0, scale 0.01
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int a = 0; a < 3; ++a)
      storeLe(records.data() + 20 * i + 4 * a, static_cast<std::int32_t>(std::lround(points.positions[i][a] * 100)));
  const std::vector<std::uint8_t> laz = testing::assembleLaz(0, 0, records);
  std::ofstream(dir / "dense.laz", std::ios::binary)
      .write(reinterpret_cast<const char*>(laz.data()), static_cast<std::streamsize>(laz.size()));
  std::filesystem::remove(dir / "dense.ply");

  const Scene scene = Scene::open(dir.path());
  EXPECT_EQ(scene.inventory().dense_path.filename(), "dense.laz");
  EXPECT_EQ(scene.inventory().dense_points, points.size());
  auto dense = scene.openDensePoints();
  const PointChunk enu = readAllPoints(*dense);
  ASSERT_EQ(enu.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_LT((enu.positions[i] - scene.georeference().modelToEnu(points.positions[i])).norm(), 0.01);
}

TEST(Scene, SplitJsonOverridesTheDefault) {
  testing::TempDir dir;
  testing::writeMiniScene(dir.path());
  writeJsonFile(dir / "split.json", {{"train", {"img_1.png"}}, {"test", {"img_2.png", "img_3.png"}}});
  const Scene scene = Scene::open(dir.path());
  EXPECT_EQ(scene.testViews().size(), 2u);
  EXPECT_FALSE(scene.views()[0].test);
  writeJsonFile(dir / "split.json", {{"train", {"img_9.png"}}, {"test", nlohmann::json::array()}});
  EXPECT_THROW(Scene::open(dir.path()), Error);
}

// Integers of outside files that fuzzing found taken on trust (fuzz/regressions): a float beyond
// int's range as an image's width in the segmenter's cameras.json or a SAM mask's height, and a class
// id that a conversion to int would wrap to 0.
TEST(OutsideFiles, IntegersBeyondTheirRangeAreOneLineErrors) {
  const std::filesystem::path regressions = "fuzz/regressions";
  const auto error = [](const std::function<void()>& read) {
    try {
      read();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto cameras = regressions / "segmenter_cameras" / "width_a_float_beyond_int.json";
  EXPECT_EQ(error([&] { readSegmenterCameras(cameras); }),
            cameras.string() + ": image \"a.png\": width must be an integer from 1 to 1000000");
  const auto masks = regressions / "sam_json" / "height_a_float_beyond_int.json";
  EXPECT_EQ(error([&] { readSamMaskJson(masks); }), masks.string() + ": mask 0: its height must be an integer from 1 to 100000");
  const auto classes = regressions / "classes_json" / "id_that_wraps_to_zero.json";
  EXPECT_EQ(error([&] { ClassTable::fromJsonFile(classes); }), classes.string() + ": class id must be an integer from 0 to 1");
}

}  // namespace
}  // namespace aerial_lift
