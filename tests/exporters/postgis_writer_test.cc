// writePostgis against a real throwaway PostgreSQL 15 + PostGIS server: rows, SRID, geometry
// types, areas, closed solids and attribute values read back with psql; exporting a run again
// replaces its rows; a table of another SRID, a database without PostGIS, an unknown role or an
// unreachable server is a one-line error that changes nothing; a connection cut in the middle of a
// feed leaves the table as it was.
#include "aerial_lift/exporters/postgis_writer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <thread>

#include "aerial_lift/core/error.h"
#include "building_test_inventory.h"
#include "export_test_points.h"
#include "postgres_server.h"

namespace aerial_lift {
namespace {

class PostgisWriter : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    try {
      server_ = new testing::PostgresServer;
    } catch (const std::exception& e) {
      start_error_ = e.what();
    }
  }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  void SetUp() override { ASSERT_NE(server_, nullptr) << start_error_; }

  static testing::PostgresServer* server_;
  static std::string start_error_;
};

testing::PostgresServer* PostgisWriter::server_ = nullptr;
std::string PostgisWriter::start_error_;

TEST_F(PostgisWriter, WritesOneRowPerBuildingAndReplacesARunOnReexport) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory inventory = testing::testInventory(georeference);
  const BuildingExportContext run_a{inventory, georeference, utmCrs(49, true), "run-a", {}, "aerial_lift test"};
  writePostgis(server_->dsn(), run_a);
  writePostgis(server_->dsn(), run_a);
  EXPECT_EQ(server_->query("SELECT count(*) FROM aerial_lift_buildings"), "3\n");

  EXPECT_EQ(server_->query("SELECT DISTINCT ST_SRID(footprint), ST_SRID(lod12), GeometryType(footprint), "
                           "ST_NDims(footprint), GeometryType(lod12) FROM aerial_lift_buildings"),
            "32649|32649|MULTIPOLYGON|3|POLYHEDRALSURFACE\n");
  EXPECT_EQ(server_->query("SELECT building_id, ST_IsValid(footprint), ST_IsClosed(lod12), "
                           "lod22 IS NOT NULL AND ST_IsClosed(lod22), ST_NumInteriorRings(ST_GeometryN(footprint, 1)) "
                           "FROM aerial_lift_buildings ORDER BY building_id"),
            "1|t|t|f|0\n2|t|t|f|1\n3|t|t|t|0\n");
  // UTM areas: the ground areas (the attribute) times the squared scale factor, about 1.0014.
  EXPECT_EQ(server_->query("SELECT building_id, footprint_area_m2, round((ST_Area(footprint) / footprint_area_m2 - "
                           "1.0014)::numeric * 1000) FROM aerial_lift_buildings ORDER BY building_id"),
            "1|240|0\n2|950|0\n3|150|0\n");
  EXPECT_EQ(server_->query("SELECT height, height_70p, roof_type, n_points, n_roof_planes, round(ground_z::numeric, 3), "
                           "software FROM aerial_lift_buildings WHERE building_id = 3"),
            "10|8.8|slanted|2400|2|3.000|aerial_lift test\n");
  // The LoD 1.2 solid spans ground_z to roof_z_70p (ellipsoidal heights near the origin).
  EXPECT_EQ(server_->query("SELECT round(ST_ZMin(lod12)::numeric, 2), round(ST_ZMax(lod12)::numeric, 2), "
                           "round(ST_ZMax(lod22)::numeric, 2) FROM aerial_lift_buildings WHERE building_id = 3"),
            "3.00|11.80|13.00\n");

  // Another run lives beside it; re-exporting that run with fewer buildings replaces its rows.
  BuildingInventory two = inventory;
  two.buildings.pop_back();
  const BuildingExportContext run_b{two, georeference, utmCrs(49, true), "run-b", {}, "aerial_lift test"};
  writePostgis(server_->dsn(), run_b);
  EXPECT_EQ(server_->query("SELECT run_id, count(*) FROM aerial_lift_buildings GROUP BY run_id ORDER BY run_id"),
            "run-a|3\nrun-b|2\n");
  two.buildings.pop_back();
  writePostgis(server_->dsn(), run_b);
  EXPECT_EQ(server_->query("SELECT run_id, count(*) FROM aerial_lift_buildings GROUP BY run_id ORDER BY run_id"),
            "run-a|3\nrun-b|1\n");

  EXPECT_EQ(server_->query("SELECT col_description('aerial_lift_buildings'::regclass, attnum) FROM pg_attribute "
                           "WHERE attrelid = 'aerial_lift_buildings'::regclass AND attname = 'height'"),
            "roof_z_max - ground_z (m)\n");
}

TEST_F(PostgisWriter, TableOfAnotherSridIsAClearErrorThatChangesNothing) {
  const Georeference shenzhen = testing::shenzhenGeoreference();
  const BuildingInventory inventory = testing::testInventory(shenzhen);
  writePostgis(server_->dsn(), {inventory, shenzhen, utmCrs(49, true), "keep", {}, ""}, "srid_guard");
  const Georeference sydney = testing::sydneyGeoreference();
  const BuildingInventory southern = testing::testInventory(sydney);
  try {
    writePostgis(server_->dsn(), {southern, sydney, sydney.defaultCrs(), "keep", {}, ""}, "srid_guard");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("PostgreSQL host=127.0.0.1"), std::string::npos) << message;
    EXPECT_NE(message.find("SRID 32649, this export is SRID 32756"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
  EXPECT_EQ(server_->query("SELECT count(*), min(ST_SRID(footprint)) FROM srid_guard WHERE run_id = 'keep'"),
            "3|32649\n");
}

TEST_F(PostgisWriter, DatabaseWithoutPostgisAndBadTableNamesAreClearErrors) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory inventory = testing::testInventory(georeference);
  const BuildingExportContext context{inventory, georeference, utmCrs(49, true), "run", {}, ""};
  try {
    writePostgis(server_->dsn("plain"), context);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("dbname=plain user=postgres: the PostGIS extension is not installed"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(writePostgis(server_->dsn(), context, "Robert'); DROP TABLE x;--"), Error);
  const BuildingExportContext no_run{inventory, georeference, utmCrs(49, true), "", {}, ""};
  EXPECT_THROW(writePostgis(server_->dsn(), no_run), Error);
  EXPECT_EQ(server_->query("SELECT count(*) FROM pg_tables WHERE tablename = 'aerial_lift_buildings'", "plain"), "0\n");
}

TEST_F(PostgisWriter, AnUnknownRoleAndAnUnreachableServerAreOneLineErrors) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory inventory = testing::testInventory(georeference);
  const BuildingExportContext context{inventory, georeference, utmCrs(49, true), "run", {}, ""};
  const std::string role = testing::errorOf([&] { writePostgis(server_->dsn() + " user=nobody", context); });
  EXPECT_NE(role.find("cannot connect: "), std::string::npos) << role;
  EXPECT_NE(role.find("role \"nobody\" does not exist"), std::string::npos) << role;
  EXPECT_EQ(role.find('\n'), std::string::npos) << role;
  // Nothing listens on port 1.
  const std::string refused = testing::errorOf([&] { writePostgis("host=127.0.0.1 port=1 dbname=gis", context); });
  EXPECT_EQ(refused.rfind("PostgreSQL host=127.0.0.1 port=1 dbname=gis: cannot connect: ", 0), 0u) << refused;
  EXPECT_EQ(refused.find('\n'), std::string::npos) << refused;
}

TEST_F(PostgisWriter, AConnectionCutMidFeedLeavesTheTableAsItWas) {
  const Georeference georeference = testing::shenzhenGeoreference();
  BuildingInventory inventory = testing::testInventory(georeference);
  const BuildingExportContext first{inventory, georeference, utmCrs(49, true), "run-c", {}, "first feed"};
  writePostgis(server_->dsn(), first, "cut_feed");
  const std::string rows = "SELECT run_id, building_id, software FROM cut_feed ORDER BY building_id";
  const std::string before = server_->query(rows);
  ASSERT_EQ(before, "run-c|1|first feed\nrun-c|2|first feed\nrun-c|3|first feed\n");

  // Every row of the next feed waits a second in a trigger: time to end its connection there, as a
  // server going away would, after its DELETE of the run's old rows and while it inserts.
  server_->query("CREATE FUNCTION slow_insert() RETURNS trigger LANGUAGE plpgsql AS "
                 "$$ BEGIN PERFORM pg_sleep(1); RETURN NEW; END $$");
  server_->query("CREATE TRIGGER slow BEFORE INSERT ON cut_feed FOR EACH ROW EXECUTE FUNCTION slow_insert()");
  inventory.buildings.pop_back();
  const BuildingExportContext second{inventory, georeference, utmCrs(49, true), "run-c", {}, "second feed"};
  std::string error;
  std::thread feed([&] { error = testing::errorOf([&] { writePostgis(server_->dsn(), second, "cut_feed"); }); });
  std::string cut;
  for (int attempt = 0; attempt < 200 && cut != "t\n"; ++attempt) {
    cut = server_->query("SELECT coalesce(bool_or(pg_terminate_backend(pid)), false) FROM pg_stat_activity "
                         "WHERE application_name = 'aerial_lift' AND wait_event = 'PgSleep'");
    if (cut != "t\n") std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  feed.join();
  server_->query("DROP TRIGGER slow ON cut_feed");
  EXPECT_EQ(cut, "t\n");
  EXPECT_EQ(error.rfind("PostgreSQL " + server_->dsn() + ": ", 0), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_EQ(server_->query(rows), before);
  // The same feed once the server is back replaces the rows.
  writePostgis(server_->dsn(), second, "cut_feed");
  EXPECT_EQ(server_->query(rows), "run-c|1|second feed\nrun-c|2|second feed\n");
}

}  // namespace
}  // namespace aerial_lift
