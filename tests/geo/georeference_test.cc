#include "aerial_lift/geo/georeference.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "aerial_lift/core/error.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using nlohmann::json;
using testing::TempDir;

json shenzhenGeo() {
  return json::parse(R"({"origin": {"lat": 22.5431, "lon": 113.9366, "height": 0.0},
    "model_to_enu": {"scale": 1.0, "rotation": [[1,0,0],[0,1,0],[0,0,1]], "translation": [0,0,0]}})");
}

std::filesystem::path writeGeo(const TempDir& dir, const std::string& text) {
  const auto path = dir / "geo.json";
  std::ofstream(path) << text;
  return path;
}

// The message of the Error that loading `text` as geo.json throws ("" when it loads).
std::string loadErrorOfText(const std::string& text, std::filesystem::path* path_out = nullptr) {
  TempDir dir;
  const auto path = writeGeo(dir, text);
  if (path_out) *path_out = path;
  try {
    Georeference::fromJsonFile(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string loadError(const json& geo) { return loadErrorOfText(geo.dump()); }

TEST(Georeference, ReadsAValidFile) {
  json geo = shenzhenGeo();
  geo["origin"]["height"] = 12.5;
  geo["model_to_enu"] = json::parse(
      R"({"scale": 2.0, "rotation": [[0,-1,0],[1,0,0],[0,0,1]], "translation": [10, 20, 30]})");
  TempDir dir;
  const auto georeference = Georeference::fromJsonFile(writeGeo(dir, geo.dump()));
  EXPECT_DOUBLE_EQ(georeference.origin().lat, 22.5431);
  EXPECT_DOUBLE_EQ(georeference.origin().lon, 113.9366);
  EXPECT_DOUBLE_EQ(georeference.origin().height, 12.5);
  EXPECT_DOUBLE_EQ(georeference.modelToEnuTransform().scale, 2.0);
  // x_enu = 2·R·(1, 0, 0) + t with R a quarter turn about up.
  const Eigen::Vector3d enu = georeference.modelToEnu({1, 0, 0});
  EXPECT_TRUE(enu.isApprox(Eigen::Vector3d(10, 22, 30), 1e-15));
  EXPECT_LT((georeference.enuToModel(enu) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  EXPECT_EQ(georeference.defaultCrs().epsg, 32649);  // 113.9366°E lies west of 114°E
  EXPECT_EQ(georeference.defaultCrs().name, "WGS 84 / UTM zone 49N");
}

TEST(Georeference, ForcedCrsBecomesTheDefault) {
  json geo = shenzhenGeo();
  geo["crs"] = "EPSG:32650";
  const auto georeference = Georeference::fromJson(geo, "geo.json");
  EXPECT_EQ(georeference.defaultCrs().epsg, 32650);
  EXPECT_EQ(georeference.resolveCrs("").epsg, 32650);
  EXPECT_EQ(georeference.resolveCrs("utm").epsg, 32649);  // the origin's own zone
}

TEST(Georeference, JsonRoundTrip) {
  json geo = shenzhenGeo();
  geo["crs"] = "EPSG:32650";
  geo["model_to_enu"]["scale"] = 0.25;
  geo["model_to_enu"]["translation"] = {1.5, -2.5, 3.5};
  const auto again = Georeference::fromJson(Georeference::fromJson(geo, "a").toJson(), "b");
  EXPECT_EQ(again.toJson(), Georeference::fromJson(geo, "a").toJson());
  EXPECT_EQ(again.toJson()["crs"], "EPSG:32650");
  EXPECT_DOUBLE_EQ(again.modelToEnuTransform().translation.y(), -2.5);
  EXPECT_FALSE(Georeference::fromJson(shenzhenGeo(), "c").toJson().contains("crs"));
  geo["crs"] = "enu";
  EXPECT_EQ(
      Georeference::fromJson(Georeference::fromJson(geo, "d").toJson(), "e").defaultCrs().kind,
      Crs::Kind::LocalEnu);
}

TEST(Georeference, ErrorsNameTheFileAndTheProblemInOneLine) {
  std::filesystem::path path;
  const std::string message = loadErrorOfText("{}", &path);
  EXPECT_EQ(message, path.string() + ": missing \"origin\"");
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(Georeference, RejectsUnreadableFiles) {
  TempDir dir;
  try {
    Georeference::fromJsonFile(dir / "absent.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "absent.json").string() + ": not found");
  }
  EXPECT_NE(loadErrorOfText("{\"origin\": ").find("invalid JSON"), std::string::npos);
  EXPECT_NE(loadErrorOfText("[1, 2]").find("the document must be a JSON object"),
            std::string::npos);
}

TEST(Georeference, RejectsBadOrigins) {
  json geo = shenzhenGeo();
  geo["origin"].erase("height");
  EXPECT_NE(loadError(geo).find("missing \"origin.height\""), std::string::npos);
  geo = shenzhenGeo();
  geo["origin"] = 5;
  EXPECT_NE(loadError(geo).find("\"origin\" must be a JSON object"), std::string::npos);
  geo = shenzhenGeo();
  geo["origin"]["lat"] = 95.0;
  EXPECT_NE(loadError(geo).find("\"origin.lat\" is 95, outside -90..90"), std::string::npos);
  geo = shenzhenGeo();
  geo["origin"]["lon"] = -180.5;
  EXPECT_NE(loadError(geo).find("\"origin.lon\" is -180.5, outside -180..180"), std::string::npos);
  geo = shenzhenGeo();
  geo["origin"]["lat"] = "22.5";
  EXPECT_NE(loadError(geo).find("\"origin.lat\" must be a number"), std::string::npos);
  // JSON text cannot hold NaN or infinity; 1e999 overflows in the parser.
  EXPECT_NE(
      loadErrorOfText(R"({"origin": {"lat": 1e999, "lon": 0, "height": 0}})").find("invalid JSON"),
      std::string::npos);
  geo = shenzhenGeo();
  geo["origin"]["height"] = std::numeric_limits<double>::quiet_NaN();
  try {
    Georeference::fromJson(geo, "scene/geo.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "scene/geo.json: \"origin.height\" is not finite");
  }
}

TEST(Georeference, RejectsBadSimilarities) {
  json geo = shenzhenGeo();
  geo.erase("model_to_enu");
  EXPECT_NE(loadError(geo).find("missing \"model_to_enu\""), std::string::npos);
  geo = shenzhenGeo();
  geo["model_to_enu"]["rotation"] = json::parse("[[1,0,0],[0,1,0]]");
  EXPECT_NE(loadError(geo).find("\"model_to_enu.rotation\" must be 3 rows of 3 numbers"),
            std::string::npos);
  geo["model_to_enu"]["rotation"] = json::parse("[[1,0,0],[0,1,0],[0,0.5,1]]");
  EXPECT_NE(loadError(geo).find("\"model_to_enu\": rotation is not orthonormal"),
            std::string::npos);
  geo["model_to_enu"]["rotation"] = json::parse("[[1,0,0],[0,1,0],[0,0,-1]]");
  EXPECT_NE(loadError(geo).find("determinant -1"), std::string::npos);
  geo["model_to_enu"]["rotation"] = json::parse("[[1,0,0],[0,1,0],[0,null,1]]");
  EXPECT_NE(loadError(geo).find("\"model_to_enu.rotation[2]\" must be a number"),
            std::string::npos);
  geo = shenzhenGeo();
  geo["model_to_enu"]["scale"] = 0;
  EXPECT_NE(loadError(geo).find("scale must be > 0"), std::string::npos);
  geo = shenzhenGeo();
  geo["model_to_enu"]["translation"] = {1, 2};
  EXPECT_NE(loadError(geo).find("\"model_to_enu.translation\" must be an array of 3 numbers"),
            std::string::npos);
}

TEST(Georeference, RejectsUnknownCrs) {
  json geo = shenzhenGeo();
  geo["crs"] = "EPSG:4326";
  std::filesystem::path path;
  const std::string message = loadErrorOfText(geo.dump(), &path);
  EXPECT_EQ(message.rfind(path.string() + ": \"crs\": unsupported CRS \"EPSG:4326\"", 0), 0u)
      << message;
  EXPECT_NE(message.find("is not a projected CRS"), std::string::npos) << message;
  geo["crs"] = 32650;
  EXPECT_NE(loadError(geo).find("\"crs\" must be a non-empty string"), std::string::npos);
}

TEST(Georeference, PolarOriginNeedsAnExplicitCrs) {
  json geo = shenzhenGeo();
  geo["origin"]["lat"] = 85.0;
  EXPECT_NE(loadError(geo).find("outside UTM coverage"), std::string::npos);
  geo["crs"] = "enu";
  EXPECT_EQ(Georeference::fromJson(geo, "geo.json").defaultCrs().kind, Crs::Kind::LocalEnu);
}

TEST(Georeference, ResolvesCrsRequests) {
  const auto georeference = Georeference::fromJson(shenzhenGeo(), "geo.json");
  EXPECT_EQ(georeference.resolveCrs("").epsg, 32649);
  EXPECT_EQ(georeference.resolveCrs("utm").epsg, 32649);
  EXPECT_EQ(georeference.resolveCrs("UTM").epsg, 32649);
  EXPECT_EQ(georeference.resolveCrs("enu").kind, Crs::Kind::LocalEnu);
  EXPECT_EQ(georeference.resolveCrs("EPSG:32650").zone, 50);
  const Crs south = georeference.resolveCrs("epsg:32756");
  EXPECT_EQ(south.zone, 56);
  EXPECT_FALSE(south.north);
  EXPECT_EQ(georeference.resolveCrs("EPSG:32601").zone, 1);
  EXPECT_EQ(georeference.resolveCrs("EPSG:32760").zone, 60);
  // Any projected CRS in metres, national grids and compound CRSs with a vertical datum included.
  EXPECT_EQ(georeference.resolveCrs("EPSG:3857").kind, Crs::Kind::Projected);
  const Crs rd_nap = georeference.resolveCrs("EPSG:7415");
  EXPECT_EQ(rd_nap.kind, Crs::Kind::Projected);
  EXPECT_EQ(rd_nap.horizontal_epsg, 28992);
  EXPECT_EQ(rd_nap.vertical_epsg, 5709);
  EXPECT_EQ(georeference.resolveCrs("EPSG:28992+5709").horizontal_epsg, 28992);
  for (const std::string bad : {"EPSG:4326", "EPSG:4979", "EPSG:5709", "EPSG:2225", "EPSG:99999",
                                "EPSG:", "EPSG:326501", "EPSG:-32650", "garbage"}) {
    try {
      georeference.resolveCrs(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind("unsupported CRS \"" + bad + "\" (", 0), 0u) << message;
      EXPECT_NE(message.find("supported are EPSG:n"), std::string::npos) << message;
      EXPECT_NE(message.find("\"enu\""), std::string::npos);
    }
  }
}

TEST(Georeference, AtOriginUsesTheIdentity) {
  const auto georeference = Georeference::atOrigin(-33.8688, 151.2093, 40.0);
  EXPECT_EQ(georeference.modelToEnu({3, 4, 5}), Eigen::Vector3d(3, 4, 5));
  EXPECT_EQ(georeference.defaultCrs().epsg, 32756);
  EXPECT_THROW(Georeference::atOrigin(91, 0, 0), Error);
}

// GeographicLib's documented CartConvert example: "echo 33.3 44.4 6000 | CartConvert -l 33 44 20"
// prints "37288.97 33374.29 5783.64" (cut, not rounded, to the centimetre: PROJ's topocentric
// conversion gives 5783.6466 too).
TEST(Georeference, GeodeticToEnuMatchesThePublishedExample) {
  const auto georeference = Georeference::atOrigin(33, 44, 20);
  const Eigen::Vector3d enu = georeference.geodeticToEnu({33.3, 44.4, 6000});
  EXPECT_NEAR(enu.x(), 37288.97, 0.01);
  EXPECT_NEAR(enu.y(), 33374.29, 0.01);
  EXPECT_NEAR(enu.z(), 5783.64, 0.01);
  const GeodeticPoint back = georeference.enuToGeodetic(enu);
  EXPECT_NEAR(back.lat, 33.3, 1e-12);
  EXPECT_NEAR(back.lon, 44.4, 1e-12);
  EXPECT_NEAR(back.height, 6000, 1e-6);
}

}  // namespace
}  // namespace aerial_lift
