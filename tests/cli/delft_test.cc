// Buildings from a classified cloud that nobody here made: the Delft AHN3 tile (RD New + NAP
// height, EPSG:7415, no CRS record) with the official BGT footprints. `analyse --points` per
// footprint and without footprints, checked with GDAL/GEOS, ajv and npm copc, and against figures
// the test computes itself from the LAS records; the tile cut in two gives the same inventory.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>

#include <unistd.h>

#include "aerial_lift/analytics/inventory_io.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/pointcloud/las_reader.h"
#include "las_js_check.h"
#include "las_tiles.h"
#include "test_support.h"
#include "validator_tools.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;
using testing::runAerialLift;

const fs::path kDelft = testing::sharedDir() / "data/real/delft";
const std::string kTile = (kDelft / "ahn3_delft_east.las").string();
const std::string kFootprints = (kDelft / "bgt_pand_east.gpkg").string();

struct DatasetCloser {
  void operator()(GDALDataset* dataset) const { GDALClose(dataset); }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;
using Geometry = std::unique_ptr<OGRGeometry>;

Dataset openVector(const fs::path& path) {
  GDALAllRegister();
  Dataset dataset(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
  if (!dataset) throw std::runtime_error("GDAL cannot open " + path.string());
  return dataset;
}

// numpy's default percentile: linear between order statistics.
double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const double rank = p / 100.0 * (values.size() - 1);
  const std::size_t low = static_cast<std::size_t>(std::floor(rank));
  const std::size_t high = std::min(values.size() - 1, low + 1);
  return values[low] + (rank - low) * (values[high] - values[low]);
}

struct TileRecords {
  std::vector<Eigen::Vector3d> building;  // class 6
  Eigen::AlignedBox3d bounds;
};

TileRecords readTile(const std::string& path) {
  LasReader reader(path);
  TileRecords tile;
  std::vector<LasPointRecord> records;
  while (reader.readRecords(65536, records))
    for (const LasPointRecord& r : records) {
      tile.bounds.extend(r.position);
      if (r.classification == 6) tile.building.push_back(r.position);
    }
  return tile;
}

Geometry rectangle(const Eigen::AlignedBox3d& box) {
  OGRPolygon polygon;
  OGRLinearRing ring;
  ring.addPoint(box.min().x(), box.min().y());
  ring.addPoint(box.max().x(), box.min().y());
  ring.addPoint(box.max().x(), box.max().y());
  ring.addPoint(box.min().x(), box.max().y());
  ring.closeRings();
  polygon.addRing(&ring);
  return Geometry(polygon.clone());
}

// The official footprints by BAG id (RD New, as in the file).
std::map<std::string, Geometry> officialFootprints() {
  const Dataset bgt = openVector(kFootprints);
  std::map<std::string, Geometry> footprints;
  for (auto& feature : *bgt->GetLayer(0))
    footprints[feature->GetFieldAsString("identificatiebagpnd")] = Geometry(feature->GetGeometryRef()->clone());
  return footprints;
}

testing::CommandResult analyse(const std::vector<std::string>& arguments) {
  std::vector<std::string> all = {"analyse", "--quiet"};
  all.insert(all.end(), arguments.begin(), arguments.end());
  return runAerialLift(all);
}

void exportRun(const fs::path& run, const std::string& format, const fs::path& out) {
  const auto result = runAerialLift({"export", run.string(), "--format", format, "--out", out.string(), "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << format << ": " << result.err;
}

TEST(DelftLidar, OneBuildingPerOfficialFootprintWithItsIdOutlineAndHeights) {
  testing::TempDir dir;
  const fs::path run = dir / "run";
  const auto result = analyse({"--points", kTile, "--crs", "EPSG:7415", "--footprints", kFootprints, "--footprint-id",
                               "identificatiebagpnd", "--out", run.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  exportRun(run, "gpkg", dir / "buildings.gpkg");

  const TileRecords tile = readTile(kTile);
  const Geometry tile_area = rectangle(tile.bounds);
  const Dataset gpkg = openVector(dir / "buildings.gpkg");
  OGRLayer* layer = gpkg->GetLayerByName("buildings");
  ASSERT_NE(layer, nullptr);
  std::map<std::string, OGRFeature*> ours;
  std::vector<std::unique_ptr<OGRFeature>> features;
  for (auto& feature : *layer) {
    features.emplace_back(feature->Clone());
    ours[features.back()->GetFieldAsString("footprint_id")] = features.back().get();
  }
  int checked = 0;
  for (const auto& [id, official] : officialFootprints()) {
    const Geometry clipped(official->Intersection(tile_area.get()));
    std::vector<double> z;
    for (const Eigen::Vector3d& p : tile.building) {
      OGRPoint point(p.x(), p.y());
      if (clipped->Contains(&point)) z.push_back(p.z());
    }
    if (z.size() < 20) continue;
    ++checked;
    ASSERT_TRUE(ours.count(id)) << "footprint " << id << " with " << z.size() << " building points is missing";
    OGRFeature& building = *ours[id];
    Geometry outline(building.GetGeometryRef()->clone());
    outline->flattenTo2D();
    const Geometry common(outline->Intersection(clipped.get())), either(outline->Union(clipped.get()));
    EXPECT_GE(OGR_G_Area(OGRGeometry::ToHandle(common.get())) / OGR_G_Area(OGRGeometry::ToHandle(either.get())), 0.99) << id;
    EXPECT_NEAR(building.GetFieldAsDouble("roof_z_50p"), percentile(z, 50), 0.05) << id;
    EXPECT_NEAR(building.GetFieldAsDouble("roof_z_70p"), percentile(z, 70), 0.05) << id;
    EXPECT_GT(building.GetFieldAsDouble("height"), 3.0) << id;
    EXPECT_EQ(building.GetFieldAsInteger64("n_points"), static_cast<GIntBig>(z.size())) << id;
  }
  EXPECT_GE(checked, 20);
  // The footprints that gave nothing are reported with why.
  const BuildingInventory inventory = readInventory(run / "buildings" / "inventory.json");
  EXPECT_EQ(inventory.buildings.size() + inventory.skipped.size(), 28u);
  for (const SkippedFootprint& skipped : inventory.skipped) {
    EXPECT_LT(skipped.points, 20u) << skipped.footprint_id;
    EXPECT_NE(skipped.reason.find("fewer than"), std::string::npos) << skipped.reason;
  }
}

// The national LiDAR as it is delivered, LAZ: the same buildings as from its LAS twin.
TEST(DelftLidar, TheLazTileGivesTheInventoryOfItsLasTwin) {
  testing::TempDir dir;
  const std::string laz = (kDelft / "ahn3_delft_east.laz").string();
  for (const auto& [tile, run] : {std::pair{kTile, dir / "from_las"}, std::pair{laz, dir / "from_laz"}}) {
    const auto result = analyse({"--points", tile, "--crs", "EPSG:7415", "--footprints", kFootprints, "--footprint-id",
                                 "identificatiebagpnd", "--out", run.string()});
    ASSERT_EQ(result.exit_code, 0) << result.err;
  }
  const nlohmann::json from_las = readJsonFile(dir / "from_las" / "buildings" / "inventory.json");
  const nlohmann::json from_laz = readJsonFile(dir / "from_laz" / "buildings" / "inventory.json");
  ASSERT_GE(from_las["buildings"].size(), 20u);
  EXPECT_EQ(from_laz["buildings"], from_las["buildings"]);
}

TEST(DelftLidar, EveryExportRecordsTheNationalCrs) {
  testing::TempDir dir;
  const fs::path run = dir / "run";
  ASSERT_EQ(analyse({"--points", kTile, "--crs", "EPSG:7415", "--footprints", kFootprints, "--footprint-id", "identificatiebagpnd",
                     "--out", run.string()})
                .exit_code,
            0);
  for (const auto& [format, file] : std::vector<std::pair<std::string, std::string>>{
           {"gpkg", "b.gpkg"}, {"cityjson", "b.city.json"}, {"geojson", "b.geojson"}, {"las", "points.las"}})
    exportRun(run, format, dir / file);

  // GeoPackage: GDAL's validator, and the layer in EPSG:7415.
  const auto valid = testing::validateGeoPackage(dir / "b.gpkg");
  EXPECT_EQ(valid.exit_code, 0) << valid.out << valid.err;
  const Dataset gpkg = openVector(dir / "b.gpkg");
  const OGRSpatialReference* srs = gpkg->GetLayerByName("buildings")->GetSpatialRef();
  ASSERT_NE(srs, nullptr);
  EXPECT_STREQ(srs->GetAuthorityCode(nullptr), "7415");
  EXPECT_TRUE(srs->IsCompound());

  // CityJSON 2.0 schema, referenceSystem EPSG:7415, vertices in RD New metres.
  const auto city = testing::validateCityJson(dir / "b.city.json");
  EXPECT_NE(city.out.find("\"valid\":true"), std::string::npos) << city.out << city.err;
  const nlohmann::json document = readJsonFile(dir / "b.city.json");
  EXPECT_EQ(document["metadata"]["referenceSystem"], "https://www.opengis.net/def/crs/EPSG/0/7415");
  EXPECT_NEAR(document["transform"]["translate"][0].get<double>(), 85000, 100);
  EXPECT_NEAR(document["transform"]["translate"][1].get<double>(), 447450, 150);

  // GeoJSON stays WGS 84 (RFC 7946) and lands on Delft.
  const nlohmann::json geojson = readJsonFile(dir / "b.geojson");
  ASSERT_FALSE(geojson["features"].empty());
  for (const auto& feature : geojson["features"]) {
    const auto& geometry = feature["geometry"];
    const nlohmann::json parts = geometry["type"] == "Polygon" ? nlohmann::json::array({geometry["coordinates"]})
                                                              : geometry["coordinates"];
    for (const auto& part : parts)
      for (const auto& position : part[0]) {
        EXPECT_NEAR(position[0].get<double>(), 4.368, 0.005);
        EXPECT_NEAR(position[1].get<double>(), 52.012, 0.005);
      }
  }

  // LAS: the RD New + NAP WKT, the tile's own coordinates (npm copc reads it).
  const nlohmann::json las = testing::runLasJsCheck("check_las_copc.mjs", dir / "points.las", 10);
  EXPECT_NE(las.dump().find("Amersfoort / RD New + NAP height"), std::string::npos) << las.dump().substr(0, 2000);
  const auto& header = las["header"];
  EXPECT_NEAR(header["min"][0].get<double>(), 85000.0, 0.01);
  EXPECT_NEAR(header["max"][1].get<double>(), 447641.3, 0.01);
  EXPECT_EQ(header["pointCount"].get<int>(), 208432);
}

// The union of the building footprints of one inventory (RD New), inside `region`.
Geometry unionOfBuildings(const fs::path& gpkg, const OGRGeometry& region, int* count = nullptr) {
  const Dataset dataset = openVector(gpkg);
  Geometry all(new OGRMultiPolygon());
  int n = 0;
  for (auto& feature : *dataset->GetLayerByName("buildings")) {
    Geometry g(feature->GetGeometryRef()->clone());
    g->flattenTo2D();
    all.reset(all->Union(g.get()));
    ++n;
  }
  if (count) *count = n;
  return Geometry(all->Intersection(&region));
}

TEST(DelftLidar, WithoutFootprintsTheBuildingsCoverTheOfficialOnes) {
  testing::TempDir dir;
  const fs::path run = dir / "run";
  ASSERT_EQ(analyse({"--points", kTile, "--crs", "EPSG:7415", "--out", run.string()}).exit_code, 0);
  exportRun(run, "gpkg", dir / "b.gpkg");
  const Geometry tile_area = rectangle(readTile(kTile).bounds);
  Geometry official(new OGRMultiPolygon());
  for (const auto& [id, footprint] : officialFootprints()) official.reset(official->Union(footprint.get()));
  official.reset(official->Intersection(tile_area.get()));
  const Geometry hull(official->ConvexHull());
  int buildings = 0;
  const Geometry ours = unionOfBuildings(dir / "b.gpkg", *hull, &buildings);
  const Geometry common(ours->Intersection(official.get())), either(ours->Union(official.get()));
  const double iou = OGR_G_Area(OGRGeometry::ToHandle(common.get())) / OGR_G_Area(OGRGeometry::ToHandle(either.get()));
  EXPECT_GE(iou, 0.85);
  EXPECT_GE(buildings, 8);  // terraced houses of one height stay one building; roofs stepping split
  // Every piece of the building class made a building (or is counted among those that could not).
  const nlohmann::json record = readJsonFile(run / "run.json");
  EXPECT_GE(record["stages"]["ingest"]["buildings_from_class"].get<int>(), buildings);
}

// A LiDAR tile has no photos: no photo figures and no survey area unless --area gives one; with
// the western half as the area, the default inventory keeps the buildings whose centroid lies in
// it, --within all keeps the rest too, flagged partial.
TEST(DelftLidar, AGivenSurveyAreaKeepsTheBuildingsInsideIt) {
  testing::TempDir dir;
  const fs::path run = dir / "run";
  ASSERT_EQ(analyse({"--points", kTile, "--crs", "EPSG:7415", "--footprints", kFootprints, "--footprint-id",
                     "identificatiebagpnd", "--out", run.string()}).exit_code, 0);
  const fs::path inventory_path = run / "buildings" / "inventory.json";
  const BuildingInventory unbounded = readInventory(inventory_path);
  ASSERT_GE(unbounded.buildings.size(), 10u);
  EXPECT_EQ(unbounded.survey.source, "");
  for (const Building& b : unbounded.buildings) {
    EXPECT_FALSE(b.quality.photos.has_value());
    EXPECT_FALSE(b.quality.in_survey_area.has_value());
    EXPECT_NEAR(b.quality.mean_confidence, 1.0, 1e-9) << "a given classification";
    EXPECT_TRUE(std::isfinite(b.quality.roof_nodata_fraction));
  }

  Eigen::AlignedBox3d west = readTile(kTile).bounds;
  west.max().x() = 0.5 * (west.min().x() + west.max().x());
  const Geometry half = rectangle(west);
  {  // GeoJSON in RD New (the legacy "crs" member, which GDAL reads)
    std::ofstream out(dir / "west.geojson");
    out << "{\"type\": \"FeatureCollection\", \"crs\": {\"type\": \"name\", \"properties\": {\"name\": "
           "\"urn:ogc:def:crs:EPSG::28992\"}}, \"features\": [{\"type\": \"Feature\", \"properties\": {}, "
           "\"geometry\": {\"type\": \"Polygon\", \"coordinates\": [[";
    const OGRLinearRing* ring = half->toPolygon()->getExteriorRing();
    for (int i = 0; i < ring->getNumPoints(); ++i)
      out << (i ? ", " : "") << "[" << std::setprecision(12) << ring->getX(i) << ", " << ring->getY(i) << "]";
    out << "]]}}]}\n";
  }
  const std::string west_file = (dir / "west.geojson").string();
  ASSERT_EQ(analyse({run.string(), "--area", west_file}).exit_code, 0);
  const BuildingInventory inside = readInventory(inventory_path);
  EXPECT_EQ(inside.survey.source, west_file);
  EXPECT_GT(inside.survey.left_out, 0u);
  EXPECT_EQ(inside.buildings.size() + inside.survey.left_out, unbounded.buildings.size());
  for (const Building& b : inside.buildings) {
    ASSERT_TRUE(b.quality.in_survey_area.has_value());
    EXPECT_TRUE(*b.quality.in_survey_area) << b.footprint_id;
  }
  // An export that has to analyse again keeps the recorded area.
  fs::remove(inventory_path);
  exportRun(run, "gpkg", dir / "west.gpkg");
  EXPECT_EQ(openVector(dir / "west.gpkg")->GetLayerByName("buildings")->GetFeatureCount(),
            static_cast<GIntBig>(inside.buildings.size()));

  ASSERT_EQ(analyse({run.string(), "--area", west_file, "--within", "all"}).exit_code, 0);
  const BuildingInventory all = readInventory(inventory_path);
  ASSERT_EQ(all.buildings.size(), unbounded.buildings.size());
  std::size_t outside = 0;
  for (const Building& b : all.buildings)
    if (!*b.quality.in_survey_area) {
      ++outside;
      EXPECT_EQ(b.quality.grade, "partial");
      EXPECT_EQ(b.quality.notes.rfind("outside the survey area", 0), 0u) << b.quality.notes;
    }
  EXPECT_EQ(outside, inside.survey.left_out);
}

TEST(DelftLidar, TheTileCutInTwoGivesTheSameInventory) {
  testing::TempDir dir;
  // A cut at x = 85030 runs through several BGT footprints.
  int crossing = 0;
  for (const auto& [id, footprint] : officialFootprints()) {
    OGREnvelope envelope;
    footprint->getEnvelope(&envelope);
    crossing += envelope.MinX < 85030 && envelope.MaxX > 85030;
  }
  ASSERT_GE(crossing, 3);
  testing::splitLasFile(kTile, dir / "west.las", dir / "east.las", [](const Eigen::Vector3d& p) { return p.x() < 85030.0; });
  const std::vector<std::string> tiles = {"--points", (dir / "west.las").string(), (dir / "east.las").string()};
  const std::vector<std::string> whole = {"--points", kTile};
  const std::vector<std::string> per_footprint = {"--crs", "EPSG:7415", "--footprints", kFootprints, "--footprint-id",
                                                  "identificatiebagpnd"};
  const auto run = [&](const std::vector<std::string>& input, bool footprints, const std::string& name) {
    std::vector<std::string> arguments = input;
    if (footprints) arguments.insert(arguments.end(), per_footprint.begin(), per_footprint.end());
    else arguments.insert(arguments.end(), {"--crs", "EPSG:7415"});
    arguments.insert(arguments.end(), {"--out", (dir / name).string()});
    const auto result = analyse(arguments);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return readInventory(dir / name / "buildings" / "inventory.json");
  };
  // Per footprint: the same buildings with the same figures.
  const BuildingInventory a = run(whole, true, "whole"), b = run(tiles, true, "tiles");
  ASSERT_EQ(a.buildings.size(), b.buildings.size());
  for (std::size_t k = 0; k < a.buildings.size(); ++k) {
    EXPECT_EQ(a.buildings[k].footprint_id, b.buildings[k].footprint_id);
    EXPECT_EQ(a.buildings[k].n_points, b.buildings[k].n_points);
    EXPECT_NEAR(a.buildings[k].roof_z_50p, b.buildings[k].roof_z_50p, 1e-6);
    EXPECT_NEAR(a.buildings[k].footprint_area_m2, b.buildings[k].footprint_area_m2, 1e-6);
  }
  // Without footprints: as many buildings, the same area within 1 %.
  const BuildingInventory c = run(whole, false, "whole_traced"), d = run(tiles, false, "tiles_traced");
  EXPECT_EQ(c.buildings.size(), d.buildings.size());
  const auto total = [](const BuildingInventory& inventory) {
    double sum = 0;
    for (const Building& building : inventory.buildings) sum += building.footprint_area_m2;
    return sum;
  };
  EXPECT_NEAR(total(d), total(c), 0.01 * total(c));
}

TEST(DelftLidar, FootprintsComeAndGoAndABadSourceLeavesTheRunAsItWas) {
  testing::TempDir dir;
  const fs::path run = dir / "run";
  ASSERT_EQ(analyse({"--points", kTile, "--crs", "EPSG:7415", "--out", run.string()}).exit_code, 0);
  const BuildingInventory traced = readInventory(run / "buildings" / "inventory.json");
  const auto with = analyse({run.string(), "--footprints", kFootprints, "--footprint-id", "identificatiebagpnd"});
  ASSERT_EQ(with.exit_code, 0) << with.err;
  const std::size_t official = readInventory(run / "buildings" / "inventory.json").buildings.size();
  EXPECT_GT(official, traced.buildings.size());
  // A source that fails is not recorded: the run keeps its footprints.
  const auto bad = analyse({run.string(), "--footprints", kFootprints, "--footprint-id", "pand_id"});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_EQ(readJsonFile(run / "run.json")["footprints"]["id_field"], "identificatiebagpnd");
  // Forgotten, the points get their ids from the class again: the traced buildings come back.
  const auto without = analyse({run.string(), "--no-footprints"});
  ASSERT_EQ(without.exit_code, 0) << without.err;
  const BuildingInventory again = readInventory(run / "buildings" / "inventory.json");
  ASSERT_EQ(again.buildings.size(), traced.buildings.size());
  for (std::size_t k = 0; k < again.buildings.size(); ++k) {
    EXPECT_EQ(again.buildings[k].n_points, traced.buildings[k].n_points);
    EXPECT_TRUE(again.buildings[k].footprint_id.empty());
  }
  const auto ignored = analyse({run.string(), "--crs", "EPSG:28992"});
  EXPECT_NE(ignored.exit_code, 0);
  EXPECT_NE(ignored.err.find("are for --points"), std::string::npos) << ignored.err;
}

TEST(DelftLidar, ARunInUseByAnotherProcessIsRefusedAndLeftAsItWas) {
  testing::TempDir dir;
  const fs::path run = dir / "run";
  ASSERT_EQ(analyse({"--points", kTile, "--crs", "EPSG:7415", "--out", run.string()}).exit_code, 0);
  const std::string inventory = readJsonFile(run / "buildings" / "inventory.json").dump();
  const std::string record = readJsonFile(run / "run.json").dump();
  {
    const RunLock held(run);  // this test process is the other writer
    const auto refused = analyse({run.string(), "--footprints", kFootprints, "--footprint-id", "identificatiebagpnd"});
    EXPECT_NE(refused.exit_code, 0);
    // One line naming the run and the holder (this test's pid and command line).
    const std::string prefix = "aerial_lift: error: " + run.string() + ": in use by another aerial_lift process (pid " + std::to_string(::getpid()) + ": ";
    const std::string suffix = "); wait for it to finish or stop it\n";
    EXPECT_EQ(refused.err.rfind(prefix, 0), 0u) << refused.err;
    ASSERT_GE(refused.err.size(), suffix.size());
    EXPECT_EQ(refused.err.substr(refused.err.size() - suffix.size()), suffix) << refused.err;
    EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
    EXPECT_EQ(readJsonFile(run / "buildings" / "inventory.json").dump(), inventory);
    EXPECT_EQ(readJsonFile(run / "run.json").dump(), record);
  }
  const auto after = analyse({run.string(), "--footprints", kFootprints, "--footprint-id", "identificatiebagpnd"});
  EXPECT_EQ(after.exit_code, 0) << after.err;
}

TEST(DelftLidar, AFileWithoutCrsAndNoCrsOptionIsAOneLineError) {
  testing::TempDir dir;
  const auto result = analyse({"--points", kTile, "--out", (dir / "run").string()});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_EQ(testing::countLines(result.err), 1) << result.err;
  EXPECT_NE(result.err.find(kTile + ": records no CRS: give it with --crs"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir / "run"));
  const auto no_field = analyse({"--points", kTile, "--crs", "EPSG:7415", "--footprints", kFootprints, "--footprint-id",
                                 "pand_id", "--out", (dir / "run2").string()});
  EXPECT_NE(no_field.exit_code, 0);
  EXPECT_NE(no_field.err.find("has no field \"pand_id\""), std::string::npos) << no_field.err;
  EXPECT_FALSE(fs::exists(dir / "run2"));
}

}  // namespace
}  // namespace aerial_lift
