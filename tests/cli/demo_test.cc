// The whole chain end to end on the tiny synthetic city (few iterations): `demo` writes every
// deliverable, readable by our readers and by GDAL, prints the summary, and resumes without
// repeating stages; `analyse`, `export` and `eval` on its run, and their bad-input errors.

#include <gtest/gtest.h>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "aerial_lift/analytics/inventory_io.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/field/checkpoint.h"
#include "aerial_lift/geo/crs_transform.h"
#include "aerial_lift/pointcloud/las_reader.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/scene/scene.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;
using testing::runAerialLift;

// One demo run for the checks below (ctest runs every TEST in its own process, so the checks on
// the demo's output are one TEST that calls them in turn).
struct Demo {
  testing::TempDir dir;
  fs::path root = dir / "demo";
  testing::CommandResult result;
};

std::size_t fileLines(const fs::path& path) {
  std::ifstream in(path);
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines;
}

void expectEveryDeliverableAndTheSummary(const Demo& d) {
  for (const char* row : {"2-D building IoU", "3-D mIoU over the dense points", "PQ^scene buildings", "PSNR",
                          "building footprint IoU", "stage times", "train geometry", "points.las"})
    EXPECT_NE(d.result.out.find(row), std::string::npos) << row << "\n" << d.result.out;
  EXPECT_NE(d.result.err.find("[train geometry]"), std::string::npos) << "progress goes to stderr";

  const fs::path exports = d.root / "export";
  const Scene scene = Scene::open(d.root / "scene", {false});
  const BuildingInventory inventory = readInventory(d.root / "run" / "buildings" / "inventory.json");
  ASSERT_FALSE(inventory.buildings.empty());
  const std::size_t buildings = inventory.buildings.size();

  // Points: every dense point, in the origin's UTM zone near the origin.
  LasReader las(exports / "points.las");
  EXPECT_EQ(las.count(), scene.inventory().dense_points);
  EXPECT_EQ(las.crs().epsg, scene.georeference().defaultCrs().epsg);
  const Eigen::Vector3d origin = CrsTransform(scene.georeference(), scene.georeference().defaultCrs()).fromEnu({0, 0, 0});
  EXPECT_NEAR(las.header().min.x(), origin.x(), 1000.0);
  EXPECT_NEAR(las.header().min.y(), origin.y(), 1000.0);
  EXPECT_EQ(PlyReader(exports / "points.ply").count(), las.count());
  EXPECT_GT(fs::file_size(exports / "points.drc"), 0u);

  // Buildings: one mesh of each format per building, and one feature/row per building.
  std::size_t meshes = 0;
  for (const auto& entry : fs::directory_iterator(exports / "meshes")) meshes += entry.is_regular_file();
  EXPECT_EQ(meshes, 3 * buildings);
  const nlohmann::json city = readJsonFile(exports / "buildings.city.json");
  EXPECT_EQ(city["type"], "CityJSON");
  EXPECT_EQ(city["CityObjects"].size(), buildings);
  EXPECT_EQ(readJsonFile(exports / "buildings.geojson")["features"].size(), buildings);
  EXPECT_EQ(fileLines(exports / "buildings.csv"), buildings + 1);
  GDALAllRegister();
  auto* gpkg = static_cast<GDALDataset*>(GDALOpenEx((exports / "buildings.gpkg").c_str(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr));
  ASSERT_NE(gpkg, nullptr);
  EXPECT_EQ(gpkg->GetLayer(0)->GetFeatureCount(), static_cast<GIntBig>(buildings));
  GDALClose(gpkg);
  EXPECT_NE(testing::readFile(exports / "report.html").find("<html"), std::string::npos);

  // The evaluation of the run, 3-D figures included, is kept for the report.
  const nlohmann::json eval = readJsonFile(d.root / "run" / "eval.json");
  const double miou = eval["points"]["semantic"]["miou"];
  EXPECT_GT(miou, 0.0);
  EXPECT_LE(miou, 100.0);
  EXPECT_TRUE(eval["buildings"].contains("median_footprint_iou"));
  EXPECT_TRUE(eval["grouped_labels"].contains("groups"));
  // The masks were grouped in the ground plan: ids the same in every view, for the instance field.
  const nlohmann::json group = readJsonFile(d.root / "run" / "run.json")["stages"]["group:groups"];
  EXPECT_EQ(group["method"], "plan");
  EXPECT_EQ(group["consistent_ids"], true);
  EXPECT_GE(group["plan"]["cell_m"].get<double>(), 0.5);  // the options it grouped with are recorded
  EXPECT_EQ(group["plan"]["min_area_m2"], 50.0);
  EXPECT_TRUE(eval["points"]["building_pq"].contains("ids_per_true_building"));
  // Field figures inside the scene box (where the fields are defined) and over all pixels.
  const double outside = eval["fields"]["labelled_pixels_outside_box_pct"];
  EXPECT_GE(outside, 0.0);
  EXPECT_LE(outside, 100.0);
  for (const char* figure : {"instance_pq", "instance_pq_all_pixels"}) {
    const double pq = eval["fields"][figure]["pq"];
    EXPECT_GE(pq, 0.0) << figure;
    EXPECT_LE(pq, 100.0) << figure;
  }
}

void expectRerunSkipsDoneStages(const Demo& d) {
  const auto again = runAerialLift({"demo", "--preset", "tiny", "--out", d.root.string()});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("train geometry: already done"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("query dense points: already done"), std::string::npos) << again.err;
}

void expectExportsInEveryCrs(const Demo& d) {
  const testing::TempDir out;
  const std::string run = (d.root / "run").string();
  const auto las = runAerialLift({"--quiet", "export", run, "--format", "LAS", "--out", (out / "enu.las").string(), "--crs", "enu"});
  ASSERT_EQ(las.exit_code, 0) << las.err;
  EXPECT_EQ(LasReader(out / "enu.las").crs().epsg, 0);  // local ENU has no EPSG code
  const auto zone = runAerialLift({"--quiet", "export", run, "--format", "geojson", "--out", (out / "b.geojson").string()});
  EXPECT_EQ(zone.exit_code, 0) << zone.err;
  EXPECT_TRUE(fs::exists(out / "b.geojson"));
}

void expectBadExportsToBeOneLineErrorsThatWriteNothing(const Demo& d) {
  const testing::TempDir out;
  const std::string run = (d.root / "run").string();
  struct Case {
    std::vector<std::string> arguments;
    const char* message;
  };
  const std::vector<Case> cases = {
      {{"--quiet", "export", run, "--format", "shapefile", "--out", (out / "x.shp").string()}, "unknown export format 'shapefile'"},
      {{"--quiet", "export", run, "--format", "las", "--out", (out / "x.las").string(), "--crs", "EPSG:4326"}, "EPSG:4326"},
      {{"--quiet", "export", (out / "no-run").string(), "--format", "las", "--out", (out / "x.las").string()}, "run.json"},
      {{"--quiet", "export", run, "--format", "las", "--out", (out / "missing" / "x.las").string()}, "missing"},
  };
  for (const Case& c : cases) {
    const auto result = runAerialLift(c.arguments);
    EXPECT_EQ(result.exit_code, 1) << c.message;
    EXPECT_EQ(testing::countLines(result.err), 1) << result.err;
    EXPECT_NE(result.err.find(c.message), std::string::npos) << result.err;
  }
  std::size_t left = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out.path())) left += entry.is_regular_file();
  EXPECT_EQ(left, 0u) << "nothing half-written";
}

void expectCorruptPrototypesToBeAOneLineErrorNamingTheCheckpoint(const Demo& d) {
  const testing::TempDir dir;
  const fs::path run = dir / "run";
  fs::copy(d.root / "run", run, fs::copy_options::recursive);
  Checkpoint instance = Checkpoint::read(run / "checkpoints" / "instance.ckpt");
  instance.meta()["prototypes"] = nlohmann::json::array({{{"centroid", {1.0}}}});  // no extent, short centroid
  instance.write(run / "checkpoints" / "instance.ckpt");
  const auto result = runAerialLift(
      {"--quiet", "render", (d.root / "scene").string(), "--run", run.string(), "--out", (dir / "images").string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(testing::countLines(result.err), 1) << result.err;
  EXPECT_NE(result.err.find("instance.ckpt"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir / "images"));
}

// The NeRF path with official footprints (here the city's true ones): one building per footprint,
// its outline and id kept; exported in a national grid (CGCS2000 / 3-degree Gauss-Kruger CM 114E).
void expectOfficialFootprintsAndANationalGrid(const Demo& d) {
  const testing::TempDir dir;
  const fs::path run = dir / "run";
  fs::copy(d.root / "run", run, fs::copy_options::recursive);
  const fs::path truth = d.root / "scene" / "gt" / "buildings.geojson";
  const auto analysed = runAerialLift({"--quiet", "analyse", run.string(), "--footprints", truth.string(), "--footprint-id", "building_id"});
  ASSERT_EQ(analysed.exit_code, 0) << analysed.err;
  const BuildingInventory inventory = readInventory(run / "buildings" / "inventory.json");
  ASSERT_FALSE(inventory.buildings.empty());
  std::map<std::string, double> true_area;
  const nlohmann::json true_buildings = readJsonFile(truth);
  for (const auto& feature : true_buildings["features"])
    true_area[std::to_string(feature["properties"]["building_id"].get<int>())] = feature["properties"]["footprint_area_m2"];
  for (const Building& building : inventory.buildings) {
    ASSERT_TRUE(true_area.count(building.footprint_id)) << building.footprint_id;
    // Outlines inside the scene box are the true ones (those cut by the box are smaller).
    EXPECT_LE(building.footprint_area_m2, true_area[building.footprint_id] * 1.001) << building.footprint_id;
  }
  const auto gpkg = runAerialLift({"--quiet", "export", run.string(), "--format", "gpkg", "--out", (dir / "b.gpkg").string(),
                                   "--crs", "EPSG:4547"});
  ASSERT_EQ(gpkg.exit_code, 0) << gpkg.err;
  GDALAllRegister();
  auto* dataset = static_cast<GDALDataset*>(GDALOpenEx((dir / "b.gpkg").c_str(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr));
  ASSERT_NE(dataset, nullptr);
  EXPECT_STREQ(dataset->GetLayerByName("buildings")->GetSpatialRef()->GetAuthorityCode(nullptr), "4547");
  OGREnvelope envelope;
  ASSERT_EQ(dataset->GetLayerByName("buildings")->GetExtent(&envelope), OGRERR_NONE);
  EXPECT_NEAR(envelope.MinX, 494000, 3000);  // easting first, whatever the CRS's own axis order
  EXPECT_NEAR(envelope.MinY, 2494000, 3000);
  GDALClose(dataset);

  // The field's building ids come back through query, not analyse.
  const auto forget = runAerialLift({"--quiet", "analyse", run.string(), "--no-footprints"});
  EXPECT_NE(forget.exit_code, 0);
  EXPECT_NE(forget.err.find("--no-footprints` gives the field's back"), std::string::npos) << forget.err;
  const auto query = runAerialLift({"--quiet", "query", (d.root / "scene").string(), "--run", run.string(), "--no-footprints"});
  ASSERT_EQ(query.exit_code, 0) << query.err;
  ASSERT_EQ(runAerialLift({"--quiet", "analyse", run.string()}).exit_code, 0);
  const BuildingInventory from_field = readInventory(run / "buildings" / "inventory.json");
  ASSERT_FALSE(from_field.buildings.empty());
  for (const Building& building : from_field.buildings) EXPECT_TRUE(building.footprint_id.empty());
}

// The survey edge: the photos' survey area, every building's photo and quality figures; the default
// inventory holds the buildings inside it (and complete ones outside), --within all the rest too,
// flagged partial; a bad --area is a one-line error that leaves the inventory as it was.
void expectTheSurveyEdge(const Demo& d) {
  const testing::TempDir dir;
  const fs::path run = dir / "run";
  fs::copy(d.root / "run", run, fs::copy_options::recursive);
  const fs::path inventory_path = run / "buildings" / "inventory.json";
  const BuildingInventory surveyed = readInventory(inventory_path);
  EXPECT_EQ(surveyed.survey.source, "photos");
  EXPECT_EQ(surveyed.survey.within, "survey");
  EXPECT_GT(area(surveyed.survey.area), 1000.0);
  for (const Building& b : surveyed.buildings) {
    ASSERT_TRUE(b.quality.photos.has_value()) << b.id;
    EXPECT_GT(*b.quality.photos, 0) << b.id;
    ASSERT_TRUE(b.quality.in_survey_area.has_value()) << b.id;
    EXPECT_TRUE(*b.quality.in_survey_area || b.quality.grade == "complete") << b.id;
    EXPECT_EQ(b.quality.lod12_validity, "valid") << b.id;
    EXPECT_TRUE(std::isfinite(b.quality.rmse_lod12_m)) << b.id;
    EXPECT_TRUE(std::isfinite(b.quality.mean_confidence)) << b.id;
    EXPECT_TRUE(b.quality.grade == "complete" || b.quality.grade == "partial" || b.quality.grade == "unreliable") << b.id;
  }
  const auto all = runAerialLift({"--quiet", "analyse", run.string(), "--within", "all"});
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const BuildingInventory everything = readInventory(inventory_path);
  EXPECT_EQ(everything.buildings.size(), surveyed.buildings.size() + surveyed.survey.left_out);
  std::size_t outside = 0;
  for (const Building& b : everything.buildings)
    if (!*b.quality.in_survey_area && b.quality.grade != "complete") {
      ++outside;
      EXPECT_EQ(b.quality.notes.rfind("outside the survey area", 0), 0u) << b.quality.notes;
    }
  EXPECT_EQ(outside, surveyed.survey.left_out);

  const std::string before = testing::readFile(inventory_path);
  const auto bad = runAerialLift({"--quiet", "analyse", run.string(), "--area", (dir / "no-such-area.geojson").string()});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_EQ(testing::countLines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("no-such-area.geojson"), std::string::npos) << bad.err;
  EXPECT_EQ(testing::readFile(inventory_path), before);
}

TEST(Demo, WholeChainOnTheTinyCity) {
  Demo d;
  d.result = runAerialLift({"demo", "--preset", "tiny", "--iters", "40", "--out", d.root.string()});
  ASSERT_EQ(d.result.exit_code, 0) << d.result.err;
  expectEveryDeliverableAndTheSummary(d);
  expectRerunSkipsDoneStages(d);
  expectExportsInEveryCrs(d);
  expectBadExportsToBeOneLineErrorsThatWriteNothing(d);
  expectCorruptPrototypesToBeAOneLineErrorNamingTheCheckpoint(d);
  expectOfficialFootprintsAndANationalGrid(d);
  expectTheSurveyEdge(d);
}

TEST(Analyse, RunWithoutQueryIsAClearError) {
  const testing::TempDir dir;
  const fs::path scene = dir / "tiny";
  ASSERT_EQ(runAerialLift({"--quiet", "synth", "--preset", "tiny", "--seed", "3", "--out", scene.string()}).exit_code, 0);
  const fs::path run = dir / "run";
  ASSERT_EQ(runAerialLift({"--quiet", "train", scene.string(), "--run", run.string(), "--stage", "geometry", "--iters", "2"}).exit_code, 0);
  const auto result = runAerialLift({"analyse", run.string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("labelled.ply"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("query"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace aerial_lift
