// writeViewer: the folder the page loads. Every point lands in exactly one tile with its attributes
// and raw class, tiles lie in the manifest with their counts and bounds, a tile's first points are
// spread over it (shuffled), the page and three.js are there, and the buildings, inventory rows
// and footprints are in the viewer's frame; the base layer is the points from above, north up. A
// raw-label count that does not match is an error that leaves nothing.
#include "aerial_lift/exporters/viewer_writer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>
#include <map>
#include <tuple>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/geo/crs.h"
#include "aerial_lift/pointcloud/memory_point_source.h"
#include "building_test_inventory.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using testing::TempDir;

// A 300 m x 200 m field of points on a 0.5 m grid (240 000 points), with attributes from the index.
PointChunk gridPoints() {
  PointChunk points;
  for (int row = 0; row < 400; ++row)
    for (int column = 0; column < 600; ++column) {
      const std::size_t i = points.size();
      points.positions.push_back(Eigen::Vector3d(-100.0 + 0.5 * column, -80.0 + 0.5 * row, 0.01 * (column % 50)));
      points.colors.push_back({static_cast<std::uint8_t>(i % 251), static_cast<std::uint8_t>(row % 256), 7});
      points.classes.push_back(static_cast<std::uint8_t>(i % 5));
      points.building_ids.push_back(static_cast<std::uint32_t>(i % 1000));
      points.confidences.push_back(static_cast<std::uint8_t>(i % 256));
    }
  return points;
}

struct Tile {
  std::vector<float> positions;
  std::vector<std::uint32_t> ids;
  std::vector<std::uint8_t> colors, classes, raw, confidence;
};

Tile readTile(const std::filesystem::path& path, std::size_t n) {
  const std::string bytes = testing::readFile(path);
  EXPECT_EQ(bytes.size(), n * 22);
  Tile tile;
  std::size_t offset = 0;
  const auto take = [&](auto& values, std::size_t count) {
    values.resize(count);
    std::memcpy(values.data(), bytes.data() + offset, count * sizeof(values[0]));
    offset += count * sizeof(values[0]);
  };
  take(tile.positions, 3 * n);
  take(tile.ids, n);
  take(tile.colors, 3 * n);
  take(tile.classes, n);
  take(tile.raw, n);
  take(tile.confidence, n);
  return tile;
}

// What every test gives writeViewer: the hand-made inventory in Shenzhen, the default classes and
// `points` as the cloud.
struct ViewerSetup {
  explicit ViewerSetup(PointChunk cloud) : points(std::move(cloud)) {
    input.open_points = [this] { return std::make_unique<MemoryPointSource>(points); };
    input.buildings = &context;
    input.classes = &classes;
  }
  Georeference georeference = testing::shenzhenGeoreference();
  BuildingInventory inventory = testing::testInventory(georeference);
  BuildingExportContext context{inventory, georeference, utmCrs(49, true), "run", {}, ""};
  ClassTable classes = ClassTable::defaults();
  PointChunk points;
  ViewerInput input;
};

TEST(ViewerWriter, EveryPointOnceInTilesOfShuffledPointsWithTheBuildingsInTheSameFrame) {
  ViewerSetup setup(gridPoints());
  const PointChunk& points = setup.points;
  ViewerInput& input = setup.input;
  for (std::size_t i = 0; i < points.size(); ++i) input.raw_classes.push_back(static_cast<std::uint8_t>((i / 7) % 5));
  input.title = "test";
  const TempDir dir;
  const ViewerSummary summary = writeViewer(dir / "viewer", input);
  EXPECT_EQ(summary.points, points.size());
  EXPECT_EQ(summary.buildings, 3u);
  EXPECT_GE(summary.tiles, 2u);

  for (const char* asset : {"index.html", "viewer.js", "lib/three.module.js", "lib/three.core.js",
                            "lib/jsm/loaders/GLTFLoader.js", "lib/jsm/controls/OrbitControls.js"})
    EXPECT_GT(std::filesystem::file_size(dir / "viewer" / asset), 1000u) << asset;

  const nlohmann::json manifest = readJsonFile(dir / "viewer" / "data" / "manifest.json");
  const Eigen::Vector3d origin(manifest["origin_enu"][0], manifest["origin_enu"][1], manifest["origin_enu"][2]);
  EXPECT_TRUE(manifest["points"]["raw_classes"].get<bool>());
  EXPECT_EQ(manifest["points"]["tiles"].size(), summary.tiles);

  // (x, y) on the 0.5 m grid -> the point's index; every point must come back once with its values.
  std::map<std::pair<long, long>, std::size_t> index;
  for (std::size_t i = 0; i < points.size(); ++i)
    index[{std::lround(points.positions[i].x() * 2), std::lround(points.positions[i].y() * 2)}] = i;
  std::vector<int> seen(points.size(), 0);
  std::uint64_t total = 0;
  for (const auto& entry : manifest["points"]["tiles"]) {
    const std::size_t n = entry["count"];
    total += n;
    const Tile tile = readTile(dir / "viewer" / "data" / entry["file"].get<std::string>(), n);
    Eigen::AlignedBox2d first_tenth_bounds, bounds;
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d p = origin + Eigen::Vector3d(tile.positions[3 * k], tile.positions[3 * k + 1], tile.positions[3 * k + 2]);
      for (int c = 0; c < 3; ++c) {
        EXPECT_GE(tile.positions[3 * k + c], entry["min"][c].get<double>() - 1e-6);
        EXPECT_LE(tile.positions[3 * k + c], entry["max"][c].get<double>() + 1e-6);
      }
      const auto found = index.find({std::lround(p.x() * 2), std::lround(p.y() * 2)});
      ASSERT_NE(found, index.end()) << p.transpose();
      const std::size_t i = found->second;
      ++seen[i];
      EXPECT_NEAR((p - points.positions[i]).norm(), 0.0, 1e-4);
      EXPECT_EQ(tile.ids[k], points.building_ids[i]);
      EXPECT_EQ(tile.colors[3 * k], points.colors[i][0]);
      EXPECT_EQ(tile.colors[3 * k + 1], points.colors[i][1]);
      EXPECT_EQ(tile.classes[k], points.classes[i]);
      EXPECT_EQ(tile.raw[k], input.raw_classes[i]);
      EXPECT_EQ(tile.confidence[k], points.confidences[i]);
      if (k < n / 10) first_tenth_bounds.extend(p.head<2>());
      bounds.extend(p.head<2>());
    }
    // Shuffled: the first tenth of a tile already spans most of it.
    EXPECT_GT(first_tenth_bounds.sizes().prod(), 0.8 * bounds.sizes().prod());
  }
  EXPECT_EQ(total, points.size());
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(points.size()));

  // The inventory rows by id and the footprints in the viewer's frame.
  const nlohmann::json rows = readJsonFile(dir / "viewer" / "data" / "inventory.json");
  EXPECT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows["2"]["building_id"], 2);
  const nlohmann::json footprints = readJsonFile(dir / "viewer" / "data" / "footprints.json");
  ASSERT_EQ(footprints.size(), 3u);
  double nearest = 1e300;  // building 1 has a corner at the ENU origin, on ground 2 m
  EXPECT_EQ(footprints[0]["building_id"], 1);
  for (const auto& corner : footprints[0]["rings"][0])
    nearest = std::min(nearest, (origin + Eigen::Vector3d(corner[0], corner[1], corner[2]) - Eigen::Vector3d(0, 0, 2)).norm());
  EXPECT_LT(nearest, 1e-9);
  EXPECT_GT(std::filesystem::file_size(dir / "viewer" / "data" / "buildings.glb"), 1000u);
}

TEST(ViewerWriter, TheBaseLayerShowsTheHighestPointOfEachCellNorthUp) {
  // Ground on a 1 m grid, green north of y = 0 and blue south of it, and a red 10 m square roof at
  // 5 m over ground points at x 0..10, y 20..30.
  PointChunk points;
  const auto add = [&](double x, double y, double z, Rgb8 color) {
    points.positions.push_back(Eigen::Vector3d(x, y, z));
    points.colors.push_back(color);
    points.classes.push_back(2);
    points.building_ids.push_back(0);
    points.confidences.push_back(255);
  };
  for (int y = -50; y < 50; ++y)
    for (int x = -50; x < 50; ++x) add(x + 0.5, y + 0.5, 0.0, y >= 0 ? Rgb8{0, 200, 0} : Rgb8{0, 0, 200});
  for (int y = 20; y < 30; ++y)
    for (int x = 0; x < 10; ++x) add(x + 0.5, y + 0.5, 5.0, Rgb8{220, 0, 0});
  ViewerSetup setup(points);
  const TempDir dir;
  writeViewer(dir / "viewer", setup.input);

  const nlohmann::json manifest = readJsonFile(dir / "viewer" / "data" / "manifest.json");
  const nlohmann::json& base = manifest["base_layer"];
  const cv::Mat image = cv::imread((dir / "viewer" / "data" / base["image"].get<std::string>()).string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(image.type(), CV_8UC4);
  const Eigen::Vector3d origin(manifest["origin_enu"][0], manifest["origin_enu"][1], manifest["origin_enu"][2]);
  // The pixel of an ENU ground-plan position, row 0 at the north edge; BGRA.
  const auto at = [&](double x, double y) {
    const double u = (x - origin.x() - base["min"][0].get<double>()) / (base["max"][0].get<double>() - base["min"][0].get<double>());
    const double v = (base["max"][1].get<double>() - (y - origin.y())) / (base["max"][1].get<double>() - base["min"][1].get<double>());
    return image.at<cv::Vec4b>(static_cast<int>(v * image.rows), static_cast<int>(u * image.cols));
  };
  EXPECT_EQ(at(-30.0, 40.0), cv::Vec4b(0, 200, 0, 255));   // north: green
  EXPECT_EQ(at(-30.0, -40.0), cv::Vec4b(200, 0, 0, 255));  // south: blue (B first)
  EXPECT_EQ(at(5.0, 25.0), cv::Vec4b(0, 0, 220, 255));     // the roof over the ground: red
  EXPECT_NEAR(base["z"].get<double>() + origin.z(), 0.0, 1e-9);
}

TEST(ViewerWriter, RawLabelsOfAnotherCountAreAnErrorAndLeaveNothing) {
  ViewerSetup setup(gridPoints());
  setup.input.raw_classes.assign(10, 1);
  const TempDir dir;
  EXPECT_THROW(writeViewer(dir / "viewer", setup.input), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "viewer"));
}

}  // namespace
}  // namespace aerial_lift
