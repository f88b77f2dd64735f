// `process` on a real survey: a handful of the Toledo drone photos through reconstruct (downscaled,
// so that it runs in CI time), then the whole chain without labels — a georeferenced RGB cloud that
// npm copc reads in EPSG:32617 over the flown area, the field's dense cloud, a report of what was
// skipped — and with a stand-in segmenter and SAM (tests/support/stand_in_labeller.cc) speaking the
// command protocol, the labelled chain down to the building exports.

#include <gtest/gtest.h>

#include "aerial_lift/core/json_file.h"
#include "aerial_lift/pointcloud/las_reader.h"
#include "las_js_check.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;
using testing::runAerialLift;

const fs::path kPhotos = testing::sharedDir() / "data/real/toledo/images";

// One reconstruction of six photos (two flight lines) at 240 pixels for both tests.
const fs::path& toledoScene() {
  static testing::TempDir dir;
  static const fs::path scene = [] {
    fs::create_directories(dir / "photos");
    for (const char* name : {"DJI_0061.JPG", "DJI_0062.JPG", "DJI_0065.JPG", "DJI_0072.JPG", "DJI_0073.JPG", "DJI_0074.JPG"})
      fs::copy_file(kPhotos / name, dir / "photos" / name);
    const auto result = runAerialLift({"--quiet", "reconstruct", (dir / "photos").string(), "--out", (dir / "scene").string(),
                                       "--max-size", "240"});
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return dir / "scene";
  }();
  return scene;
}

// A copy of the scene, for a test that adds labels to it.
fs::path copyOfScene(const testing::TempDir& dir) {
  fs::copy(toledoScene(), dir / "scene", fs::copy_options::recursive);
  return dir / "scene";
}

TEST(ProcessToledo, WithoutLabelsAGeoreferencedColourCloud) {
  testing::TempDir dir;
  const fs::path scene = copyOfScene(dir);
  const auto result = runAerialLift({"process", scene.string(), "--run", (dir / "run").string(), "--out",
                                     (dir / "export").string(), "--iters", "60"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json report = readJsonFile(dir / "export" / "process.json");
  std::string skipped;
  for (const auto& s : report["skipped"]) skipped += s["stage"].get<std::string>() + "; ";
  EXPECT_NE(skipped.find("semantic field"), std::string::npos) << skipped;
  EXPECT_NE(skipped.find("buildings"), std::string::npos) << skipped;
  EXPECT_TRUE(report["stages"]["geometry"].contains("held_out"));
  EXPECT_GT(report["stages"]["densify"]["points"].get<int>(), 1000);
  EXPECT_TRUE(fs::exists(dir / "run" / "points" / "field_dense.ply"));
  EXPECT_FALSE(fs::exists(dir / "export" / "buildings.gpkg"));

  // The LAS, read by npm copc: UTM 17N, over the flown area (41.549 N, 83.698 W).
  const fs::path las = dir / "export" / "points.las";
  const nlohmann::json check = testing::runLasJsCheck("check_las_copc.mjs", las, 5);
  EXPECT_NE(check["wkt"].get<std::string>().find("UTM zone 17N"), std::string::npos) << check["wkt"];
  const auto& header = check["header"];
  EXPECT_NEAR(header["min"][0].get<double>(), 275000, 3000);
  EXPECT_NEAR(header["min"][1].get<double>(), 4602500, 3000);
  EXPECT_LT(header["max"][0].get<double>() - header["min"][0].get<double>(), 1000.0);
  EXPECT_EQ(LasReader(las).crs().epsg, 32617);
}

TEST(ProcessToledo, StandInLabelCommandsRunTheLabelledChain) {
  testing::TempDir dir;
  const fs::path scene = copyOfScene(dir);
  const std::string stand_in = testing::shellQuote(STAND_IN_LABELLER);
  const auto result = runAerialLift({"process", scene.string(), "--run", (dir / "run").string(), "--out",
                                     (dir / "export").string(), "--iters", "60", "--segmenter",
                                     stand_in + " semantic {in} {out}", "--sam", stand_in + " sam {in} {out}"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  std::size_t labels = 0, masks = 0;
  for (const auto& entry : fs::directory_iterator(scene / "labels" / "semantic")) labels += entry.is_regular_file();
  for (const auto& entry : fs::directory_iterator(scene / "labels" / "sam")) masks += entry.is_regular_file();
  EXPECT_EQ(labels, 6u);
  EXPECT_EQ(masks, 6u);
  const nlohmann::json run = readJsonFile(dir / "run" / "run.json");
  for (const char* stage : {"geometry", "fusion", "semantic", "group:groups", "instance", "densify", "query", "analyse"})
    EXPECT_EQ(run["stages"][stage].value("status", ""), "done") << stage;
  EXPECT_EQ(run["stages"]["semantic"]["labels"], "fused");
  for (const char* file : {"points.las", "buildings.gpkg", "buildings.city.json", "report.html", "process.json"})
    EXPECT_TRUE(fs::exists(dir / "export" / file)) << file;

  // A label command that fails is a one-line error naming it.
  testing::TempDir other;
  const fs::path fresh = copyOfScene(other);
  const auto failing = runAerialLift({"--quiet", "process", fresh.string(), "--run", (other / "run").string(), "--out",
                                      (other / "export").string(), "--iters", "5", "--segmenter", "false {in} {out}"});
  EXPECT_NE(failing.exit_code, 0);
  EXPECT_EQ(testing::countLines(failing.err), 1) << failing.err;
  EXPECT_NE(failing.err.find("segmenter command failed"), std::string::npos) << failing.err;
  EXPECT_FALSE(fs::exists(fresh / "labels" / "semantic"));
}

}  // namespace
}  // namespace aerial_lift
