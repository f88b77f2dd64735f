// LAZ and COPC exports: the same records as the LAS export, decoded by npm laz-perf (LAZ) and read
// node by node by npm `copc` (COPC: hierarchy, every node's points inside its cube, every point
// exactly once, a subsample of the whole extent at the root); and by our reader.
#include <gtest/gtest.h>

#include <algorithm>

#include "aerial_lift/exporters/copc_octree.h"
#include "aerial_lift/exporters/point_writer_registry.h"
#include "aerial_lift/geo/crs.h"
#include "aerial_lift/pointcloud/las_format.h"
#include "aerial_lift/pointcloud/las_reader.h"
#include "aerial_lift/pointcloud/laz/laz_record_reader.h"
#include "aerial_lift/scene/class_table.h"
#include "export_test_points.h"
#include "js_check.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes rawRecords(const std::filesystem::path& path) {
  LasReader reader(path);
  Bytes all, chunk;
  while (reader.readRawRecords(100000, chunk)) all.insert(all.end(), chunk.begin(), chunk.end());
  return all;
}

Bytes fileBytes(const std::filesystem::path& path) {
  const std::string text = testing::readFile(path);
  return Bytes(text.begin(), text.end());
}

// The records of `bytes` (of `length` each) in sorted order: a set to compare regardless of order.
std::vector<Bytes> sortedRecords(const Bytes& bytes, std::size_t length) {
  std::vector<Bytes> records;
  for (std::size_t at = 0; at + length <= bytes.size(); at += length)
    records.emplace_back(bytes.begin() + at, bytes.begin() + at + length);
  std::sort(records.begin(), records.end());
  return records;
}

class LazCopcExport : public ::testing::Test {
 protected:
  void exportAs(const std::string& format, const std::filesystem::path& path, std::size_t count) {
    const PointChunk points = testing::labelledEnuPoints(count);
    const Crs crs = utmCrs(49, true);
    const auto writer = makePointWriter(format);
    testing::writeInChunks(*writer, path, testing::describePoints(points, crs, classes_), points, 30000);
  }
  testing::TempDir dir_;
  ClassTable classes_ = ClassTable::defaults();
};

TEST_F(LazCopcExport, LazHoldsTheLasRecordsAndLazPerfDecodesThem) {
  exportAs("las", dir_ / "points.las", 120000);
  exportAs("laz", dir_ / "points.laz", 120000);
  LasReader laz(dir_ / "points.laz");
  EXPECT_TRUE(laz.header().laz_compressed);
  EXPECT_EQ(laz.header().point_format, 7);
  ASSERT_NE(laz.laz(), nullptr);
  EXPECT_EQ(laz.laz()->chunks().size(), 3u);  // 50 000 points a chunk
  EXPECT_EQ(laz.laz()->parameters().chunk_size, 50000u);
  const Bytes las_records = rawRecords(dir_ / "points.las");
  EXPECT_EQ(rawRecords(dir_ / "points.laz"), las_records);
  const nlohmann::json result = testing::runJsCheck(
      "decode_laz.mjs", {(dir_ / "points.laz").string(), (dir_ / "lazperf.bin").string()});
  EXPECT_EQ(result["points"], 120000);
  EXPECT_EQ(result["format"], 7);
  EXPECT_EQ(fileBytes(dir_ / "lazperf.bin"), las_records);
  // The same VLRs as the LAS file, and LASzip's.
  LasReader las(dir_ / "points.las");
  ASSERT_EQ(laz.vlrs().size(), las.vlrs().size() + 1);
  for (std::size_t v = 0; v < las.vlrs().size(); ++v) {
    EXPECT_EQ(laz.vlrs()[v].user_id, las.vlrs()[v].user_id);
    EXPECT_EQ(laz.vlrs()[v].payload, las.vlrs()[v].payload);
  }
  EXPECT_EQ(laz.vlrs().back().user_id, "laszip encoded");
  EXPECT_LT(std::filesystem::file_size(dir_ / "points.laz") * 3,
            std::filesystem::file_size(dir_ / "points.las"));
}

TEST_F(LazCopcExport, CopcIsReadNodeByNodeByTheCopcReaderAndHoldsEveryPointOnce) {
  const std::size_t count = 250000;  // more than a leaf holds: two levels at least
  exportAs("las", dir_ / "points.las", count);
  exportAs("copc", dir_ / "points.copc.laz", count);
  const nlohmann::json copc = testing::runJsCheck(
      "check_copc.mjs", {(dir_ / "points.copc.laz").string(), (dir_ / "nodes.bin").string()});
  EXPECT_EQ(copc["header"]["pointCount"], count);
  EXPECT_EQ(copc["header"]["pointDataRecordFormat"], 7);
  EXPECT_EQ(copc["header"]["evlrCount"], 1);
  EXPECT_EQ(copc["extraBytes"], (nlohmann::json{"building_id", "confidence"}));
  ASSERT_GE(copc["nodes"].size(), 9u);
  std::size_t total = 0;
  int deepest = 0;
  for (const auto& node : copc["nodes"]) {
    SCOPED_TRACE(node["key"].get<std::string>());
    EXPECT_EQ(node["decoded"], node["pointCount"]);
    EXPECT_TRUE(node["inside"].get<bool>());
    total += node["pointCount"].get<std::size_t>();
    deepest = std::max(deepest, std::stoi(node["key"].get<std::string>()));
  }
  EXPECT_EQ(total, count);
  EXPECT_GE(deepest, 1);
  const auto& cube = copc["info"]["cube"];
  EXPECT_NEAR(copc["info"]["spacing"].get<double>(),
              (cube[3].get<double>() - cube[0].get<double>()) / 128, 1e-9);

  // Each point exactly once: the nodes' records, sorted, are the LAS file's records, sorted.
  const std::size_t length = lasPointLayout(7).size + 5;
  EXPECT_EQ(sortedRecords(fileBytes(dir_ / "nodes.bin"), length),
            sortedRecords(rawRecords(dir_ / "points.las"), length));
  // Our reader reads it as a LAZ file with one chunk per node.
  LasReader ours(dir_ / "points.copc.laz");
  EXPECT_EQ(ours.laz()->chunks().size(), copc["nodes"].size());
  EXPECT_EQ(ours.vlrs().front().user_id, "copc");
}

TEST(CopcOctree, TheRootIsAnEvenSubsampleAndEveryPointLandsOnce) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 400; ++i)
    for (int j = 0; j < 400; ++j) points.emplace_back(0.25 * i, 0.25 * j, 0.01 * ((i * 7 + j) % 50));
  CopcOctreeOptions options;
  options.leaf_points = 20000;
  const CopcOctree tree = buildCopcOctree(points, options);
  std::vector<int> seen(points.size(), 0);
  for (const CopcNode& node : tree.nodes)
    for (std::uint32_t index : node.points) ++seen[index];
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
  // The root's points spread over the whole 100 m x 100 m: each 10 m x 10 m square has some.
  const CopcNode& root = tree.nodes.front();
  EXPECT_EQ(root.key.level, 0);
  std::vector<int> squares(100, 0);
  for (std::uint32_t index : root.points)
    ++squares[std::min(9, static_cast<int>(points[index].x() / 10)) * 10 +
              std::min(9, static_cast<int>(points[index].y() / 10))];
  EXPECT_EQ(std::count(squares.begin(), squares.end(), 0), 0);
  // A node never holds more than one point per cell of its grid, unless it is a leaf.
  EXPECT_LE(root.points.size(), 128u * 128u * 128u);
  EXPECT_LT(root.points.size(), points.size() / 2);
  EXPECT_DOUBLE_EQ(tree.spacing, 2 * tree.halfsize / 128);
}

}  // namespace
}  // namespace aerial_lift
