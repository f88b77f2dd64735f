// The building writers on bad input: an unwritable destination leaves nothing behind, invalid
// buildings are refused before anything is written, an unreachable PostgreSQL server is a quick
// one-line error; an empty inventory gives valid empty files (CityJSON checked with ajv, GeoJSON
// with ogrinfo).
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <functional>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/exporters/cityjson_writer.h"
#include "aerial_lift/exporters/csv_writer.h"
#include "aerial_lift/exporters/geojson_writer.h"
#include "aerial_lift/exporters/gpkg_writer.h"
#include "aerial_lift/exporters/postgis_writer.h"
#include "aerial_lift/exporters/report_writer.h"
#include "building_test_inventory.h"
#include "test_support.h"
#include "validator_tools.h"

namespace aerial_lift {
namespace {

using testing::TempDir;
using FileWriter = std::function<void(const std::filesystem::path&, const BuildingExportContext&)>;

const std::vector<std::pair<std::string, FileWriter>>& fileWriters() {
  static const std::vector<std::pair<std::string, FileWriter>> writers = {
      {"out.city.json", writeCityJson}, {"out.geojson", writeGeoJson}, {"out.gpkg", writeGeoPackage},
      {"out.csv", writeCsv},            {"out.html", writeReport}};
  return writers;
}

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(BuildingExportErrors, UnwritableDestinationLeavesNothingBehind) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory inventory = testing::testInventory(georeference);
  const BuildingExportContext context{inventory, georeference, utmCrs(49, true), "run", {}, ""};
  for (const auto& [name, write] : fileWriters()) {
    SCOPED_TRACE(name);
    TempDir dir;
    // The destination is an existing folder: the complete temporary cannot be renamed onto it.
    std::filesystem::create_directory(dir / name);
    const std::string occupied = errorOf([&, &write = write, &name = name] { write(dir / name, context); });
    EXPECT_EQ(occupied.rfind((dir / name).string() + ": ", 0), 0u) << occupied;
    EXPECT_EQ(occupied.find('\n'), std::string::npos);
    EXPECT_EQ(testing::folderListing(dir.path()), name);
    // The parent is a regular file.
    writeTextFileAtomically(dir / "file", "x");
    const std::string not_a_folder = errorOf([&, &write = write, &name = name] { write(dir / "file" / name, context); });
    EXPECT_NE(not_a_folder.find("does not exist"), std::string::npos) << not_a_folder;
    EXPECT_EQ(testing::folderListing(dir.path()), "file " + name);
  }
}

TEST(BuildingExportErrors, InvalidBuildingsAreRefusedBeforeWriting) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const std::vector<std::pair<std::string, std::function<void(BuildingInventory&)>>> breakages = {
      {"building 2: lod12 triangle 0 refers to vertex 9999 of", [](BuildingInventory& inv) { inv.buildings[1].lod12.triangles[0][1] = 9999; }},
      {"building 3: lod22 has 15 surface types for 16 triangles", [](BuildingInventory& inv) { inv.buildings[2].lod22->surfaces.pop_back(); }},
      {"building 1: footprint outer ring has 2 points", [](BuildingInventory& inv) { inv.buildings[0].footprint[0].outer.points.resize(2); }},
      {"building 1: empty footprint", [](BuildingInventory& inv) { inv.buildings[0].footprint.clear(); }},
      {"building 1: the id is used by another building too", [](BuildingInventory& inv) { inv.buildings[2].id = 1; }},
  };
  for (const auto& [expected, breakage] : breakages) {
    SCOPED_TRACE(expected);
    BuildingInventory inventory = testing::testInventory(georeference);
    breakage(inventory);
    const BuildingExportContext context{inventory, georeference, utmCrs(49, true), "run", {}, ""};
    for (const auto& [name, write] : fileWriters()) {
      TempDir dir;
      const std::string message = errorOf([&, &write = write, &name = name] { write(dir / name, context); });
      EXPECT_EQ(message.rfind((dir / name).string() + ": " + expected, 0), 0u) << message;
      EXPECT_EQ(testing::folderListing(dir.path()), "");
    }
  }
}

TEST(BuildingExportErrors, UnreachableDatabaseIsAQuickOneLineError) {
  // A local port nobody listens on: bound by the kernel's choice, then closed.
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length), 0);
  const int port = ntohs(address.sin_port);
  close(fd);

  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory inventory = testing::testInventory(georeference);
  const BuildingExportContext context{inventory, georeference, utmCrs(49, true), "run", {}, ""};
  const std::string dsn = "host=127.0.0.1 port=" + std::to_string(port) + " dbname=gis user=me password=secret";
  const auto start = std::chrono::steady_clock::now();
  const std::string message = errorOf([&] { writePostgis(dsn, context); });
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_EQ(message.rfind("PostgreSQL host=127.0.0.1 port=" + std::to_string(port) +
                              " dbname=gis user=me: cannot connect: ", 0), 0u)
      << message;
  EXPECT_NE(message.find("Connection refused"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_EQ(message.find("secret"), std::string::npos);
  EXPECT_NE(errorOf([&] { writePostgis("no_such_keyword=1", context); }).find("PostgreSQL connection string: "),
            std::string::npos);
}

TEST(BuildingExportErrors, EmptyInventoryGivesValidEmptyCityJsonAndGeoJson) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory empty;
  const BuildingExportContext context{empty, georeference, utmCrs(49, true), "run", {}, ""};
  TempDir dir;
  writeCityJson(dir / "empty.city.json", context);
  const testing::CommandResult check = testing::validateCityJson(dir / "empty.city.json");
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  const nlohmann::json city = readJsonFile(dir / "empty.city.json");
  EXPECT_TRUE(city["CityObjects"].empty());
  EXPECT_TRUE(city["vertices"].empty());

  writeGeoJson(dir / "empty.geojson", context);
  const testing::CommandResult info =
      testing::ogrinfo("-ro -al -so " + testing::shellQuote((dir / "empty.geojson").string()));
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(testing::valueAfter(info.out, "Feature Count"), "0");
}

}  // namespace
}  // namespace aerial_lift
