// PgPointCloudWriter against a real throwaway PostgreSQL 15 server with pgPointCloud: the patches'
// point count, coordinates and labels read back with the extension's own functions; a re-run
// replaces the run's patches; a database without the extension and an abandoned feed change
// nothing.
#include "aerial_lift/exporters/pgpointcloud_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "aerial_lift/core/error.h"
#include "aerial_lift/exporters/point_export.h"
#include "aerial_lift/geo/crs_transform.h"
#include "aerial_lift/pointcloud/memory_point_source.h"
#include "aerial_lift/scene/class_table.h"
#include "building_test_inventory.h"
#include "export_test_points.h"
#include "postgres_server.h"

namespace aerial_lift {
namespace {

class PgPointCloud : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    try {
      server_ = new testing::PostgresServer;
      server_->query("CREATE EXTENSION pointcloud");
    } catch (const std::exception& e) {
      start_error_ = e.what();
    }
  }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  void SetUp() override { ASSERT_TRUE(start_error_.empty()) << start_error_; }

  // Exports `points` (ENU) in UTM 49N through the writer, as the export command does.
  static void feed(const PointChunk& points, const std::string& run, const std::string& dsn) {
    const Georeference georeference = testing::shenzhenGeoreference();
    MemoryPointSource source(points);
    PgPointCloudWriter writer(dsn, "aerial_lift_points", run);
    PointExportOptions options;
    options.chunk_points = 3000;
    exportPoints(source, georeference, utmCrs(49, true), writer, writer.target(), ClassTable::defaults(), options);
  }

  static testing::PostgresServer* server_;
  static std::string start_error_;
};

testing::PostgresServer* PgPointCloud::server_ = nullptr;
std::string PgPointCloud::start_error_;

TEST_F(PgPointCloud, PatchesHoldEveryPointOnceAndAReRunReplacesThem) {
  const PointChunk points = testing::labelledEnuPoints(12000);
  feed(points, "run-a", server_->dsn());
  const std::string sum = "SELECT sum(PC_NumPoints(pa)) FROM aerial_lift_points WHERE run_id = 'run-a'";
  EXPECT_EQ(server_->query(sum), "12000\n");
  const std::string patches = server_->query("SELECT count(*) FROM aerial_lift_points");
  feed(points, "run-a", server_->dsn());
  EXPECT_EQ(server_->query(sum), "12000\n");
  EXPECT_EQ(server_->query("SELECT count(*) FROM aerial_lift_points"), patches);
  EXPECT_GE(std::stoi(patches), 12);  // patches of at most 1 000 points
  EXPECT_EQ(server_->query("SELECT max(PC_NumPoints(pa)) <= 1000 FROM aerial_lift_points"), "t\n");

  // Every building id 1..12000 once (labelledEnuPoints: id = index + 1), the five classes' LAS
  // codes, and the SRID of the format.
  EXPECT_EQ(server_->query("SELECT count(DISTINCT PC_Get(pt, 'BuildingId')), min(PC_Get(pt, 'BuildingId')), "
                           "max(PC_Get(pt, 'BuildingId')) FROM (SELECT PC_Explode(pa) AS pt FROM aerial_lift_points) p"),
            "12000|1|12000\n");
  const ClassTable classes = ClassTable::defaults();
  std::string codes;
  std::set<int> expected;
  for (int id = 0; id < 5; ++id) expected.insert(classes.info(id).las_code);
  for (int code : expected) codes += std::to_string(code) + "\n";
  EXPECT_EQ(server_->query("SELECT DISTINCT PC_Get(pt, 'Classification')::int FROM (SELECT PC_Explode(pa) AS pt "
                           "FROM aerial_lift_points) p ORDER BY 1"),
            codes);
  EXPECT_EQ(server_->query("SELECT DISTINCT f.srid FROM aerial_lift_points p JOIN pointcloud_formats f "
                           "ON f.pcid = PC_PCId(p.pa)"),
            "32649\n");

  // A point's coordinates as the extension reads them: within the 1 mm of the scale of the LAS
  // export's position of the same point (found by its building id).
  const std::string row = server_->query(
      "SELECT PC_Get(pt, 'X'), PC_Get(pt, 'Y'), PC_Get(pt, 'Z') FROM (SELECT PC_Explode(pa) AS pt FROM "
      "aerial_lift_points) p WHERE PC_Get(pt, 'BuildingId') = 7");
  const Georeference georeference = testing::shenzhenGeoreference();
  const CrsTransform transform(georeference, utmCrs(49, true));
  const Eigen::Vector3d expected_position = transform.fromEnu(points.positions[6]);
  double x, y, z;
  ASSERT_EQ(std::sscanf(row.c_str(), "%lf|%lf|%lf", &x, &y, &z), 3) << row;
  EXPECT_NEAR(x, expected_position.x(), 0.0006);
  EXPECT_NEAR(y, expected_position.y(), 0.0006);
  EXPECT_NEAR(z, expected_position.z(), 0.0006);

  // Another run beside it.
  feed(testing::labelledEnuPoints(500), "run-b", server_->dsn());
  EXPECT_EQ(server_->query("SELECT run_id, sum(PC_NumPoints(pa)) FROM aerial_lift_points GROUP BY run_id ORDER BY 1"),
            "run-a|12000\nrun-b|500\n");
}

TEST_F(PgPointCloud, WithoutTheExtensionOrUncommittedNothingChanges) {
  std::string message;
  try {
    feed(testing::labelledEnuPoints(100), "run-c", server_->dsn("plain"));
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("the pointcloud extension is not installed"), std::string::npos) << message;
  // Named without its password.
  std::string with_password;
  try {
    feed(testing::labelledEnuPoints(100), "run-c", server_->dsn("plain") + " password=s3cret");
  } catch (const Error& e) {
    with_password = e.what();
  }
  EXPECT_NE(with_password.find("dbname=plain"), std::string::npos) << with_password;
  EXPECT_EQ(with_password.find("s3cret"), std::string::npos) << with_password;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_EQ(server_->query("SELECT to_regclass('aerial_lift_points') IS NULL", "plain"), "t\n");

  {
    PgPointCloudWriter writer(server_->dsn(), "abandoned_points", "run-abandoned");
    const ClassTable classes = ClassTable::defaults();
    const PointSetDescription description =
        testing::describePoints(testing::labelledEnuPoints(10), utmCrs(49, true), classes);
    writer.open(writer.target(), description);
    writer.write(testing::labelledEnuPoints(10));
    EXPECT_EQ(server_->query("SELECT to_regclass('abandoned_points') IS NULL"), "t\n") << "not before commit()";
  }  // destroyed before commit(): rolled back, the table's creation with it
  EXPECT_EQ(server_->query("SELECT to_regclass('abandoned_points') IS NULL"), "t\n");
}

}  // namespace
}  // namespace aerial_lift
