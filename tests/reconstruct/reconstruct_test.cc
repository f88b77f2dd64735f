// reconstruct on a handful of the real Toledo drone photos (two flight lines of one camera), in CI
// time: registration, reprojection error, the georeference's residuals, the scene that info and the
// rest of the chain accept; photos without GPS need --origin and then say that the scale is unknown.

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <opencv2/imgcodecs.hpp>

#include "aerial_lift/core/json_file.h"
#include "aerial_lift/scene/scene.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;
using testing::runAerialLift;

const fs::path kPhotos = testing::sharedDir() / "data/real/toledo/images";
// Two neighbouring flight lines of the FC350 (GPS positions off one line).
const std::vector<std::string> kSubset = {"DJI_0061.JPG", "DJI_0062.JPG", "DJI_0065.JPG", "DJI_0066.JPG",
                                          "DJI_0072.JPG", "DJI_0073.JPG", "DJI_0074.JPG", "DJI_0075.JPG"};

// The names in a folder (what a command left behind).
std::set<std::string> entriesOf(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

fs::path subset(const testing::TempDir& dir, bool strip_exif = false, std::size_t count = kSubset.size()) {
  const fs::path photos = dir / "photos";
  fs::create_directories(photos);
  for (std::size_t k = 0; k < count; ++k) {
    if (strip_exif) cv::imwrite((photos / kSubset[k]).string(), cv::imread((kPhotos / kSubset[k]).string()));
    else fs::copy_file(kPhotos / kSubset[k], photos / kSubset[k]);
  }
  return photos;
}

TEST(Reconstruct, RealPhotosBecomeAGeoreferencedScene) {
  testing::TempDir dir;
  const fs::path scene_path = dir / "scene";
  const fs::path photos = subset(dir);
  // "scene/" names the folder itself; the altitudes are above the take-off point, 190 m above sea level.
  const auto result = runAerialLift({"reconstruct", photos.string(), "--out", scene_path.string() + "/", "--altitude-offset", "190"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("mean reprojection error"), std::string::npos);
  EXPECT_NE(result.err.find("[features (camera 1)]"), std::string::npos) << "progress per COLMAP step";
  EXPECT_EQ(entriesOf(dir.path()), (std::set<std::string>{"photos", "scene"}));

  const nlohmann::json report = readJsonFile(scene_path / "reconstruction.json");
  EXPECT_GE(report["model"]["registered"].get<int>(), 7);
  EXPECT_LT(report["model"]["mean_reprojection_error_px"].get<double>(), 1.5);
  EXPECT_EQ(report["matcher"], "exhaustive");
  EXPECT_EQ(report["georeference"]["method"], "gps");
  EXPECT_LE(report["georeference"]["median_residual_m"].get<double>(), 5.0);

  const auto info = runAerialLift({"info", scene_path.string(), "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const nlohmann::json described = nlohmann::json::parse(info.out);
  EXPECT_EQ(described["crs"]["code"], "EPSG:32617");
  EXPECT_TRUE(described["scale_known"].get<bool>());
  EXPECT_GE(described["sparse_points"].get<int>(), 1000);
  // The ENU origin sits at the photos' mean GPS position: the camera centres fly at about its height.
  const Scene scene = Scene::open(scene_path);
  EXPECT_NEAR(scene.georeference().origin().lat, 41.5487, 0.001);
  // EXIF altitude (about 120 m) + 190 m, made ellipsoidal with the EGM96 geoid (-36.05 m here, cs2cs).
  EXPECT_NEAR(scene.georeference().origin().height, 120.0 + 190.0 - 36.05, 3.0);
  EXPECT_NE(report["georeference"]["heights"].get<std::string>().find("geoid -36.0"), std::string::npos)
      << report["georeference"]["heights"];
  for (const View& view : scene.views()) EXPECT_NEAR(view.center.z(), 0.0, 10.0) << view.name;

  const auto again = runAerialLift({"reconstruct", photos.string(), "--out", scene_path.string()});
  EXPECT_NE(again.exit_code, 0);
  EXPECT_NE(again.err.find("exists already"), std::string::npos) << again.err;
}

TEST(Reconstruct, PhotosWithoutGpsNeedAnOriginAndHaveNoScale) {
  testing::TempDir dir;
  const fs::path photos = subset(dir, true, 6);
  const auto refused = runAerialLift({"--quiet", "reconstruct", photos.string(), "--out", (dir / "no").string()});
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_EQ(testing::countLines(refused.err), 1) << refused.err;
  EXPECT_NE(refused.err.find("0 of 6 photos have a GPS position"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--origin"), std::string::npos);
  EXPECT_EQ(entriesOf(dir.path()), (std::set<std::string>{"photos"}));

  const auto placed = runAerialLift({"reconstruct", photos.string(), "--out", (dir / "placed").string(), "--origin",
                                     "41.5487,-83.6987,180", "--max-size", "400"});
  ASSERT_EQ(placed.exit_code, 0) << placed.err;
  EXPECT_NE(placed.err.find("scale (model units, not metres)"), std::string::npos) << placed.err;
  EXPECT_EQ(readJsonFile(dir / "placed" / "geo.json")["crs"], "ENU");
  const auto info = runAerialLift({"info", (dir / "placed").string()});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("unknown: placed without GPS"), std::string::npos) << info.out;
  const Scene scene = Scene::open(dir / "placed");
  EXPECT_NEAR(scene.georeference().origin().lat, 41.5487, 1e-9);
  EXPECT_EQ(scene.views().front().width(), 400);
  // Upright: the photos look down.
  for (const View& view : scene.views()) EXPECT_LT((view.rotation.transpose() * Eigen::Vector3d::UnitZ()).z(), -0.9) << view.name;

  const auto bad = runAerialLift({"reconstruct", photos.string(), "--out", (dir / "bad").string(), "--origin", "north"});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("expected LAT,LON"), std::string::npos) << bad.err;
}

TEST(Reconstruct, AFailingColmapIsAOneLineErrorAndLeavesNothing) {
  testing::TempDir dir;
  const fs::path photos = subset(dir, false, 3);
  const auto failed = testing::runCommand("AERIAL_LIFT_COLMAP=false " + testing::shellQuote(std::getenv("AERIAL_LIFT_BIN")) +
                                          " --quiet reconstruct " + testing::shellQuote(photos.string()) + " --out " +
                                          testing::shellQuote((dir / "scene").string()));
  EXPECT_NE(failed.exit_code, 0);
  EXPECT_EQ(testing::countLines(failed.err), 1) << failed.err;
  EXPECT_NE(failed.err.find("COLMAP feature_extractor failed (exit code 1)"), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find("feature_extractor.log"), std::string::npos) << failed.err;
  EXPECT_EQ(entriesOf(dir.path()), (std::set<std::string>{"photos", "scene.colmap-logs"}));
  EXPECT_TRUE(fs::exists(dir / "scene.colmap-logs" / "feature_extractor.log")) << "the log the message names is kept";
  const auto missing = testing::runCommand("AERIAL_LIFT_COLMAP=/nonexistent/colmap " +
                                           testing::shellQuote(std::getenv("AERIAL_LIFT_BIN")) + " --quiet reconstruct " +
                                           testing::shellQuote(photos.string()) + " --out " +
                                           testing::shellQuote((dir / "scene").string()));
  EXPECT_NE(missing.err.find("COLMAP is not installed"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace aerial_lift
