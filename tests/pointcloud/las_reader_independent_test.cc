// Our LAS reader against independent readings of the same real files: npm `copc` and
// @loaders.gl/las (tests/js; run `npm ci --prefix tests/js` first).
#include <gtest/gtest.h>

#include <map>

#include "aerial_lift/pointcloud/las_reader.h"
#include "las_js_check.h"
#include "las_test_files.h"

namespace aerial_lift {
namespace {

using testing::sharedLas;

constexpr int kComparedPoints = 2000;

std::vector<LasPointRecord> allRecords(LasReader& reader) {
  std::vector<LasPointRecord> all, chunk;
  while (reader.readRecords(20000, chunk)) all.insert(all.end(), chunk.begin(), chunk.end());
  return all;
}

TEST(LasReaderIndependent, CopcReadsAutzenAsWeDo) {
  const auto path = sharedLas("valid", "autzen_trim_7.las");
  const nlohmann::json copc = testing::runLasJsCheck("check_las_copc.mjs", path, kComparedPoints);
  LasReader reader(path);
  const LasHeader& h = reader.header();
  const auto& ch = copc["header"];
  EXPECT_EQ(ch["pointCount"], h.pointCount());
  EXPECT_EQ(ch["pointDataRecordFormat"], h.point_format);
  EXPECT_EQ(ch["pointDataOffset"], h.point_data_offset);
  EXPECT_EQ(ch["globalEncoding"], h.global_encoding);
  EXPECT_EQ(ch["generatingSoftware"], h.generating_software);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(ch["min"][a], h.min[a]);
    EXPECT_EQ(ch["max"][a], h.max[a]);
    EXPECT_EQ(ch["scale"][a], h.scale[a]);
  }
  ASSERT_EQ(copc["vlrs"].size(), reader.vlrs().size());
  for (std::size_t v = 0; v < reader.vlrs().size(); ++v) {
    EXPECT_EQ(copc["vlrs"][v]["userId"], reader.vlrs()[v].user_id);
    EXPECT_EQ(copc["vlrs"][v]["recordId"], reader.vlrs()[v].record_id);
    EXPECT_EQ(copc["vlrs"][v]["contentLength"], reader.vlrs()[v].payload.size());
  }
  EXPECT_EQ(copc["wkt"], reader.crs().wkt);

  const std::vector<LasPointRecord> records = allRecords(reader);
  ASSERT_EQ(copc["pointCount"], records.size());
  std::map<int, std::uint64_t> class_counts;
  for (const auto& r : records) ++class_counts[r.classification];
  for (const auto& [code, n] : class_counts)
    EXPECT_EQ(copc["classCounts"][std::to_string(code)], n);

  const auto& p = copc["points"];
  for (int i = 0; i < kComparedPoints; ++i) {
    const LasPointRecord& r = records[i];
    SCOPED_TRACE("point " + std::to_string(i));
    ASSERT_NEAR(p["X"][i].get<double>(), r.position.x(), 1e-6);
    ASSERT_NEAR(p["Y"][i].get<double>(), r.position.y(), 1e-6);
    ASSERT_NEAR(p["Z"][i].get<double>(), r.position.z(), 1e-6);
    ASSERT_EQ(p["Intensity"][i], r.intensity);
    ASSERT_EQ(p["ReturnNumber"][i], r.return_number);
    ASSERT_EQ(p["NumberOfReturns"][i], r.number_of_returns);
    ASSERT_EQ(p["Classification"][i], r.classification);
    ASSERT_EQ(p["ScanDirectionFlag"][i], r.scan_direction ? 1 : 0);
    ASSERT_EQ(p["UserData"][i], r.user_data);
    ASSERT_NEAR(p["ScanAngle"][i].get<double>(), r.scan_angle, 1e-9);
    ASSERT_EQ(p["PointSourceId"][i], r.point_source_id);
    ASSERT_EQ(p["GpsTime"][i], r.gps_time);
    ASSERT_EQ(p["Red"][i], r.rgb[0]);
    ASSERT_EQ(p["Green"][i], r.rgb[1]);
    ASSERT_EQ(p["Blue"][i], r.rgb[2]);
  }
}

TEST(LasReaderIndependent, LoadersGlReadsTheLas12AndLas14FilesAsWeDo) {
  for (const char* name : {"simple.las", "test1_4.las"}) {
    SCOPED_TRACE(name);
    const auto path = sharedLas("valid", name);
    const nlohmann::json loaders =
        testing::runLasJsCheck("check_las_loaders.mjs", path, kComparedPoints);
    LasReader reader(path);
    const std::vector<LasPointRecord> records = allRecords(reader);
    ASSERT_EQ(loaders["count"], records.size());
    Eigen::Vector3d low = Eigen::Vector3d::Constant(INFINITY), high = -low;
    for (const auto& r : records) {
      low = low.cwiseMin(r.position);
      high = high.cwiseMax(r.position);
    }
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(loaders["bounds"]["min"][a].get<double>(), low[a], 1e-6);
      EXPECT_NEAR(loaders["bounds"]["max"][a].get<double>(), high[a], 1e-6);
    }
    const auto& points = loaders["points"];
    ASSERT_EQ(points.size(), std::min<std::size_t>(kComparedPoints, records.size()));
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (int a = 0; a < 3; ++a)
        ASSERT_NEAR(points[i]["position"][a].get<double>(), records[i].position[a], 1e-6) << i;
      ASSERT_EQ(points[i]["classification"], records[i].classification) << i;
      ASSERT_EQ(points[i]["intensity"], records[i].intensity) << i;
    }
  }
}

}  // namespace
}  // namespace aerial_lift
