// `aerial_lift classify`: the 3-D point baseline as a command. Trained on one tiny synthetic city's
// true classes and applied to another's dense cloud, scored by eval; trained on one part of the
// Delft AHN3 tile and applied to the other, compared with the classes it was delivered with and
// analysed into buildings; bad model files and clouds are one-line errors that write nothing.

#include <gtest/gtest.h>

#include <fstream>

#include "aerial_lift/analytics/inventory_io.h"
#include "aerial_lift/core/json_file.h"
#include "las_tiles.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;
using testing::runAerialLift;

const fs::path kDelftTile = testing::sharedDir() / "data/real/delft/ahn3_delft_east.las";

TEST(ClassifyCommand, TrainedOnOneCityLabelsAnotherWhichEvalScores) {
  testing::TempDir dir;
  const fs::path model = dir / "model.yml.gz", run = dir / "run";
  auto result = runAerialLift({"--quiet", "classify", "train", "--scene", testing::tinySyntheticScene(2).string(), "--trees", "20",
                               "--out", model.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  result = runAerialLift({"--quiet", "classify", "apply", testing::tinySyntheticScene(1).string(), "--run", run.string(), "--model",
                          model.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json stage = readJsonFile(run / "run.json").at("stages").at("classify");
  EXPECT_EQ(stage.at("status"), "done");
  EXPECT_GT(stage.at("buildings_from_class").get<int>(), 0);

  result = runAerialLift({"--quiet", "eval", testing::tinySyntheticScene(1).string(), "--run", run.string(), "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json figures = nlohmann::json::parse(result.out).at("points").at("semantic");
  // A classifier that called every point ground would score 1/4 of this city's mIoU, one that
  // learnt nothing about roofs no building IoU.
  EXPECT_GT(figures.at("miou").get<double>(), 55.0) << figures.dump();
  EXPECT_GT(figures.at("building_iou").get<double>(), 75.0) << figures.dump();

  result = runAerialLift({"--quiet", "analyse", run.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_FALSE(readInventory(run / "buildings" / "inventory.json").buildings.empty());

  // A run whose points come from the fields is not overwritten.
  nlohmann::json record = readJsonFile(run / "run.json");
  record["stages"]["query"] = {{"status", "done"}};
  std::ofstream(run / "run.json") << record.dump();
  result = runAerialLift({"--quiet", "classify", "apply", testing::tinySyntheticScene(1).string(), "--run", run.string(), "--model",
                          model.string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("run.json: holds the fields' labelled points"), std::string::npos) << result.err;
}

TEST(ClassifyCommand, RealLidarClassifiedByAModelOfAnotherPartOfTheTile) {
  testing::TempDir dir;
  const fs::path north = dir / "north.las", south = dir / "south.las", model = dir / "north.yml", run = dir / "south_run";
  testing::splitLasFile(kDelftTile, north, south, [](const Eigen::Vector3d& p) { return p.y() >= 447527.0; });
  auto result = runAerialLift({"--quiet", "classify", "train", "--points", north.string(), "--crs", "EPSG:7415", "--trees", "20",
                               "--out", model.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  result = runAerialLift({"--quiet", "classify", "apply", "--points", south.string(), "--crs", "EPSG:7415", "--model",
                          model.string(), "--out", run.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json stage = readJsonFile(run / "run.json").at("stages").at("classify");
  const nlohmann::json iou = stage.at("agreement_with_given_classes").at("class_iou");
  EXPECT_GT(iou.at("ground").get<double>(), 85.0) << iou.dump();
  EXPECT_GT(iou.at("building").get<double>(), 60.0) << iou.dump();
  EXPECT_GT(iou.at("unlabelled").get<double>(), 70.0) << iou.dump();  // AHN's class 1: trees, street furniture
  result = runAerialLift({"--quiet", "analyse", run.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_GE(readInventory(run / "buildings" / "inventory.json").buildings.size(), 3u);
  result = runAerialLift({"--quiet", "export", run.string(), "--format", "las", "--out", (dir / "south_classified.las").string()});
  EXPECT_EQ(result.exit_code, 0) << result.err;

  // Colour features asked of a cloud without colours: one line naming the cloud, no run written.
  const fs::path colour_model = dir / "colour.yml";
  result = runAerialLift({"--quiet", "classify", "train", "--scene", testing::tinySyntheticScene(2).string(), "--trees", "5",
                          "--out", colour_model.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  result = runAerialLift({"--quiet", "classify", "apply", "--points", south.string(), "--crs", "EPSG:7415", "--model",
                          colour_model.string(), "--out", (dir / "colour_run").string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("south.las: has no colours"), std::string::npos) << result.err;
  EXPECT_EQ(testing::countLines(result.err), 1) << result.err;
  EXPECT_FALSE(fs::exists(dir / "colour_run"));
}

TEST(ClassifyCommand, BadModelFileIsOneLineNamingItAndWritesNothing) {
  testing::TempDir dir;
  std::ofstream(dir / "model.yml") << "%YAML:1.0\n---\nforest: 1\n";
  const auto result = runAerialLift({"--quiet", "classify", "apply", "--points", kDelftTile.string(), "--crs", "EPSG:7415",
                                     "--model", (dir / "model.yml").string(), "--out", (dir / "run").string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("model.yml: is not a point classifier"), std::string::npos) << result.err;
  EXPECT_EQ(testing::countLines(result.err), 1) << result.err;
  EXPECT_FALSE(fs::exists(dir / "run"));
  const auto no_source = runAerialLift({"--quiet", "classify", "train", "--out", (dir / "m.yml").string()});
  EXPECT_EQ(no_source.exit_code, 1);
  EXPECT_NE(no_source.err.find("give --scene SCENE... or --points FILE..."), std::string::npos) << no_source.err;
}

}  // namespace
}  // namespace aerial_lift
