// The tiny synthetic scene: a valid scene folder that independent tools accept, whose ground truth
// agrees with the geometry, generated deterministically.

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/scene/colmap_model_io.h"
#include "aerial_lift/scene/depth_map.h"
#include "aerial_lift/scene/scene.h"
#include "aerial_lift/synth/city_mesh.h"
#include "aerial_lift/synth/label_noise.h"
#include "test_support.h"
#include "tiny_scene.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

using testing::runAerialLift;
using testing::runCommand;
using testing::shellQuote;
using testing::tinyCity;
using testing::tinyScene;

TEST(SynthScene, TinySceneOpensWithFullChecksAndHoldsEveryPart) {
  const Scene scene = Scene::open(tinyScene());  // reads every image, depth, label and mask header
  ASSERT_EQ(scene.views().size(), 10u);
  EXPECT_EQ(scene.testViews().size(), 2u);  // split.json: every 8th image in capture order
  EXPECT_TRUE(scene.findView("nadir_0001.png")->test);
  const auto& inventory = scene.inventory();
  EXPECT_EQ(inventory.depth_maps, 10);
  EXPECT_EQ(inventory.semantic_labels, 10);
  EXPECT_EQ(inventory.sam_png, 10);
  EXPECT_GT(inventory.dense_points, 5000u);
  EXPECT_GT(scene.model().points.size(), 300u);
  EXPECT_DOUBLE_EQ(scene.metresPerModelUnit(), 0.25);
  EXPECT_GT((scene.georeference().modelToEnuTransform().rotation - Eigen::Matrix3d::Identity()).norm(), 0.5);
  for (const char* model : {"SIMPLE_RADIAL", "PINHOLE"}) {
    bool found = false;
    for (const auto& [id, camera] : scene.model().cameras) found |= cameraModelName(camera.model) == model;
    EXPECT_TRUE(found) << model;
  }
  // Representative content in the views: several buildings (one of them large), trees, cars, roads.
  std::set<int> buildings, classes;
  double largest_roof = 0;
  for (const View& view : scene.views()) {
    const cv::Mat1w ids = readSingleChannelImage(tinyScene() / "gt" / "instance" / (view.stem + ".png"), CV_16U);
    const cv::Mat1b gt = readSingleChannelImage(tinyScene() / "gt" / "semantic" / (view.stem + ".png"), CV_8U);
    std::map<int, int> counts;
    for (int y = 0; y < ids.rows; ++y)
      for (int x = 0; x < ids.cols; ++x) {
        if (ids(y, x)) buildings.insert(ids(y, x)), ++counts[ids(y, x)];
        classes.insert(gt(y, x));
      }
    if (view.name.rfind("nadir", 0) == 0)
      for (const auto& [id, n] : counts) largest_roof = std::max(largest_roof, n / double(ids.total()));
  }
  EXPECT_GE(buildings.size(), 3u);
  EXPECT_GE(largest_roof, 0.1);
  EXPECT_EQ(classes, (std::set<int>{synth_class::kBuilding, synth_class::kGround, synth_class::kCar, synth_class::kTree}));
  bool road = false;
  for (const Car& car : tinyCity().cars) road |= tinyCity().groundAt(car.center.x(), car.center.y()).surface == SurfaceKind::Road;
  EXPECT_TRUE(road);
}

TEST(SynthScene, TrueDepthAgreesWithTheTerrainAndTheCameraAltitude) {
  const Scene scene = Scene::open(tinyScene());
  const City& city = tinyCity();
  const View& view = *scene.findView("nadir_0002.png");
  const cv::Mat1f depth = readColmapDepthMap(tinyScene() / "gt" / "depth" / (view.name + ".geometric.bin"));
  const cv::Mat1b classes = readSingleChannelImage(tinyScene() / "gt" / "semantic" / (view.stem + ".png"), CV_8U);
  const double scale = scene.metresPerModelUnit();
  int checked = 0;
  for (int row = 0; row < view.height(); row += 3)
    for (int col = 0; col < view.width(); col += 3) {
      if (classes(row, col) != synth_class::kGround) continue;
      // Lift the pixel with the scene's (ENU) pose and the distorted camera: it lies on the terrain.
      const Eigen::Vector2d n = view.camera->pixelToNormalized({col + 0.5, row + 0.5});
      const Eigen::Vector3d ray = view.rotation.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0);
      const Eigen::Vector3d point = view.center + depth(row, col) * scale * ray;
      ASSERT_NEAR(point.z(), city.terrain.height(point.x(), point.y()), 0.02) << col << "," << row;
      ++checked;
    }
  EXPECT_GT(checked, 200);
  // The nadir camera looks straight down: the centre pixel's depth is its height above the ground
  // (altitude 100 m = 400 model units).
  const int col = view.width() / 2, row = view.height() / 2;
  const Eigen::Vector2d n = view.camera->pixelToNormalized({col + 0.5, row + 0.5});
  const Eigen::Vector3d ground = view.center + depth(row, col) * scale * (view.rotation.transpose() * Eigen::Vector3d(n.x(), n.y(), 1));
  if (classes(row, col) == synth_class::kGround) {
    EXPECT_NEAR(depth(row, col) * scale, view.center.z() - city.terrain.height(ground.x(), ground.y()), 0.3);
  }
  EXPECT_NEAR(view.center.z(), 100.0, 0.5);
  // The MVS depth is the true depth with ~0.1 % noise and a few per cent of holes.
  const cv::Mat1f mvs = scene.loadDepth(view) / scale;
  double error = 0;
  int valid = 0;
  for (int r = 0; r < view.height(); ++r)
    for (int c = 0; c < view.width(); ++c)
      if (mvs(r, c) > 0) error += std::abs(mvs(r, c) - depth(r, c)) / depth(r, c), ++valid;
  const double holes = 1.0 - valid / double(mvs.total());
  EXPECT_GT(holes, 0.01);
  EXPECT_LT(holes, 0.15);
  EXPECT_NEAR(error / valid, 0.001 * std::sqrt(2 / M_PI), 0.0002);
}

TEST(SynthScene, SparsePointsProjectOntoTheirObservationsInTheModelFrame) {
  const SparseModel model = readSparseModel(tinyScene() / "sparse");
  double worst = 0, sum = 0;
  int count = 0;
  for (const auto& [id, point] : model.points) {
    ASSERT_GE(point.track.size(), 2u);
    for (const TrackElement& element : point.track) {
      const Image& image = model.images.at(element.image_id);
      const Observation& observation = image.observations.at(element.point2D_index);
      ASSERT_EQ(observation.point3D_id, id);
      const Eigen::Vector3d x = image.rotationMatrix() * point.xyz + image.translation;
      ASSERT_GT(x.z(), 0);
      const Eigen::Vector2d pixel = model.cameras.at(image.camera_id).normalizedToPixel(x.head<2>() / x.z());
      const double e = (pixel - observation.xy).norm();
      worst = std::max(worst, e), sum += e, ++count;
    }
  }
  EXPECT_LT(worst, 2.5);  // 0.3 px noise: > 8σ never
  EXPECT_NEAR(sum / count, 0.3 * std::sqrt(M_PI / 2), 0.05);
}

TEST(SynthScene, DenseCloudAndItsTruthShareTheOrderAndFewAreOutliers) {
  PlyReader dense(tinyScene() / "dense.ply"), truth(tinyScene() / "gt" / "points.ply");
  ASSERT_EQ(dense.count(), truth.count());
  EXPECT_TRUE(dense.hasNormals());
  EXPECT_TRUE(dense.hasColors());
  PointChunk a, b;
  std::uint64_t outliers = 0, buildings = 0, total = 0;
  std::set<std::uint32_t> ids;
  while (dense.read(4096, a)) {
    ASSERT_TRUE(truth.read(a.size(), b));
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a.positions[k], b.positions[k]);
      ASSERT_NEAR(a.normals[k].norm(), 1.0f, 1e-4);
      outliers += b.classes[k] == 0;
      buildings += b.classes[k] == synth_class::kBuilding;
      if (b.building_ids[k]) ids.insert(b.building_ids[k]);
      ASSERT_EQ(b.building_ids[k] != 0, b.classes[k] == synth_class::kBuilding);
    }
    total += a.size();
  }
  EXPECT_NEAR(outliers / double(total), 0.01, 0.005);
  EXPECT_GT(buildings, total / 10);
  EXPECT_GE(ids.size(), 3u);
}

TEST(SynthScene, BuildingsGeoJsonHoldsTrueFootprintsThatGdalReads) {
  const fs::path path = tinyScene() / "gt" / "buildings.geojson";
  const nlohmann::json doc = readJsonFile(path);
  const City& city = tinyCity();
  ASSERT_EQ(doc["features"].size(), city.buildings.size());
  const Georeference geo = Georeference::fromJsonFile(tinyScene() / "geo.json");
  int with_holes = 0;
  for (const auto& feature : doc["features"]) {
    const auto& p = feature["properties"];
    const CityBuilding& b = *city.building(p["building_id"].get<std::uint32_t>());
    EXPECT_NEAR(p["height"].get<double>(), p["roof_z_max"].get<double>() - p["ground_z"].get<double>(), 1e-3);
    EXPECT_NEAR(p["footprint_area_m2"].get<double>(), b.footprintArea(), 1e-2);
    // The lon/lat rings enclose the footprint area (shoelace in ENU, holes subtracting).
    double area = 0;
    for (const auto& ring : feature["geometry"]["coordinates"]) {
      ASSERT_EQ(ring.front(), ring.back());
      for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
        const Eigen::Vector3d a = geo.geodeticToEnu({ring[k][1], ring[k][0], b.ground_z});
        const Eigen::Vector3d c = geo.geodeticToEnu({ring[k + 1][1], ring[k + 1][0], b.ground_z});
        area += (a.x() * c.y() - c.x() * a.y()) / 2;
      }
    }
    EXPECT_NEAR(area, b.footprintArea(), 1e-3 * b.footprintArea() + 0.01);
    with_holes += feature["geometry"]["coordinates"].size() > 1;
  }
  EXPECT_GT(with_holes, 0);  // courtyards
  const auto result = runCommand("ogrinfo -ro -so -al " + shellQuote(path.string()));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("Feature Count: " + std::to_string(city.buildings.size())), std::string::npos);
  EXPECT_NE(result.out.find("roof_type: String"), std::string::npos);
}

TEST(SynthScene, ColmapAndInfoAcceptTheModel) {
  const auto analyzer = runCommand("QT_QPA_PLATFORM=offscreen colmap model_analyzer --path " +
                                   shellQuote((tinyScene() / "sparse").string()));
  ASSERT_EQ(analyzer.exit_code, 0) << analyzer.out << analyzer.err;
  EXPECT_NE((analyzer.out + analyzer.err).find("Registered images: 10"), std::string::npos) << analyzer.out;
  const auto info = runAerialLift({"info", tinyScene().string()});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("10 registered"), std::string::npos) << info.out;
}

// Every file of a folder, by relative path.
std::map<std::string, std::string> folderContents(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), root).string()] = testing::readFile(entry.path());
  return files;
}

TEST(SynthCommand, IsBitIdenticalForASeedWhateverTheThreadCount) {
  testing::TempDir dir;
  const auto one = runAerialLift({"--quiet", "--threads", "1", "synth", "--preset", "tiny", "--seed", "4", "--out", (dir / "a").string()});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_TRUE(one.err.empty()) << one.err;  // --quiet
  const auto two = runAerialLift({"--threads", "2", "synth", "--preset", "tiny", "--seed", "4", "--out", (dir / "b").string()});
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_NE(two.err.find("[synth]"), std::string::npos);  // progress on stderr
  const auto a = folderContents(dir / "a"), b = folderContents(dir / "b");
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GT(a.size(), 70u);
  for (const auto& [name, bytes] : a) EXPECT_TRUE(b.count(name) && b.at(name) == bytes) << name;
  const auto other = runAerialLift({"-q", "synth", "--preset", "tiny", "--seed", "5", "--out", (dir / "c").string()});
  ASSERT_EQ(other.exit_code, 0) << other.err;
  const auto c = folderContents(dir / "c");
  for (const char* name : {"images/nadir_0001.png", "gt/city.json", "dense.ply", "sparse/points3D.txt"})
    EXPECT_NE(a.at(name), c.at(name)) << name;
  // No temporary folder is left beside the output.
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(SynthCommand, RefusesToOverwriteAFolderItDidNotWrite) {
  testing::TempDir dir;
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "thesis.tex") << "precious";
  const auto refused = runAerialLift({"-q", "synth", "--preset", "tiny", "--out", (dir / "mine").string()});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("refusing to overwrite"), std::string::npos) << refused.err;
  EXPECT_EQ(testing::countLines(refused.err), 1);
  EXPECT_EQ(testing::readFile(dir / "mine" / "thesis.tex"), "precious");
  // A previous synth output is replaced.
  ASSERT_EQ(runAerialLift({"-q", "synth", "--preset", "tiny", "--seed", "2", "--out", (dir / "s").string()}).exit_code, 0);
  std::ofstream(dir / "s" / "leftover.txt") << "old";
  const auto again = runAerialLift({"-q", "synth", "--preset", "tiny", "--seed", "3", "--out", (dir / "s").string()});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_FALSE(fs::exists(dir / "s" / "leftover.txt"));
  EXPECT_EQ(readJsonFile(dir / "s" / "gt" / "city.json")["seed"], 3);
}

TEST(SynthCommand, BadNoiseFileAndOriginAreOneLineErrors) {
  testing::TempDir dir;
  std::ofstream(dir / "noise.json") << "{\"cars\": {\"miss_probability\": 2}}";
  const auto bad = runAerialLift({"-q", "synth", "--preset", "tiny", "--noise", (dir / "noise.json").string(),
                                  "--out", (dir / "s").string()});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find((dir / "noise.json").string()), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("cars.miss_probability"), std::string::npos) << bad.err;
  EXPECT_EQ(testing::countLines(bad.err), 1);
  EXPECT_FALSE(fs::exists(dir / "s"));
  const auto missing = runAerialLift({"-q", "synth", "--preset", "tiny", "--noise", (dir / "none.json").string(),
                                      "--out", (dir / "s").string()});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("none.json"), std::string::npos) << missing.err;
  const auto origin = runAerialLift({"-q", "synth", "--preset", "tiny", "--origin", "91,10", "--out", (dir / "s").string()});
  EXPECT_EQ(origin.exit_code, 1);
  EXPECT_NE(origin.err.find("--origin"), std::string::npos) << origin.err;
  // A good override lands in gt/noise.json, and --origin in geo.json.
  std::ofstream(dir / "noise.json") << "{\"cars\": {\"miss_probability\": 0.1}}";
  const auto good = runAerialLift({"-q", "synth", "--preset", "tiny", "--noise", (dir / "noise.json").string(),
                                   "--origin", "52.0,4.37,-3", "--out", (dir / "s").string()});
  ASSERT_EQ(good.exit_code, 0) << good.err;
  EXPECT_DOUBLE_EQ(LabelNoiseModel::fromJsonFile(dir / "s" / "gt" / "noise.json").car_miss_probability, 0.1);
  const Georeference geo = Georeference::fromJsonFile(dir / "s" / "geo.json");
  EXPECT_DOUBLE_EQ(geo.origin().lat, 52.0);
  EXPECT_DOUBLE_EQ(geo.origin().height, -3.0);
}

}  // namespace
}  // namespace aerial_lift
