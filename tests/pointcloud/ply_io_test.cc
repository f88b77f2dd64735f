#include <gtest/gtest.h>

#include <fstream>

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/pointcloud/ply_writer.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

PointChunk sampleChunk(int n) {
  PointChunk chunk;
  chunk.resize(n, true, true, true);
  for (int i = 0; i < n; ++i) {
    chunk.positions[i] = {1000.5 + i, -20.25 * i, 3.125};
    chunk.normals[i] = {0, 0, 1};
    chunk.colors[i] = {static_cast<std::uint8_t>(i), 20, 30};
    chunk.classes[i] = static_cast<std::uint8_t>(i % 5);
    chunk.building_ids[i] = 70000u + i;
    chunk.confidences[i] = 200;
  }
  return chunk;
}

TEST(Ply, BinaryRoundTripInChunks) {
  testing::TempDir dir;
  PlyLayout layout;
  layout.double_positions = layout.normals = layout.colors = layout.classes = layout.building_ids = true;
  const PointChunk points = sampleChunk(10);
  PlyPointWriter writer(dir / "p.ply", layout, 10, {"crs EPSG:32650"});
  writer.write(points);
  EXPECT_FALSE(fs::exists(dir / "p.ply"));
  writer.commit();

  PlyReader reader(dir / "p.ply");
  EXPECT_EQ(reader.count(), 10u);
  EXPECT_TRUE(reader.hasNormals());
  EXPECT_TRUE(reader.hasColors());
  ASSERT_EQ(reader.comments().size(), 1u);
  EXPECT_EQ(reader.comments()[0], "crs EPSG:32650");
  PointChunk chunk;
  int seen = 0;
  while (reader.read(4, chunk)) {
    for (std::size_t i = 0; i < chunk.size(); ++i, ++seen) {
      EXPECT_EQ(chunk.positions[i], points.positions[seen]);
      EXPECT_EQ(chunk.colors[i], points.colors[seen]);
      EXPECT_EQ(chunk.classes[i], points.classes[seen]);
      EXPECT_EQ(chunk.building_ids[i], points.building_ids[seen]);
    }
  }
  EXPECT_EQ(seen, 10);
}

TEST(Ply, ReadsAsciiAndBigEndianAsColmapAndOthersWriteThem) {
  testing::TempDir dir;
  std::ofstream(dir / "a.ply") << "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 2\n"
                                  "property float x\nproperty float y\nproperty float z\n"
                                  "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                                  "element face 0\nproperty list uchar int vertex_indices\nend_header\n"
                                  "1 2 3 10 20 30\n-1.5 0 7 255 0 1\n";
  PlyReader ascii(dir / "a.ply");
  PointChunk chunk;
  ASSERT_TRUE(ascii.read(100, chunk));
  ASSERT_EQ(chunk.size(), 2u);
  EXPECT_EQ(chunk.positions[1], Eigen::Vector3d(-1.5, 0, 7));
  EXPECT_EQ(chunk.colors[1], (Rgb8{255, 0, 1}));
  EXPECT_TRUE(chunk.normals.empty());

  {
    std::ofstream big(dir / "b.ply", std::ios::binary);
    big << "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
           "property double z\nend_header\n";
    for (double v : {1.0, 2.0, -3.5}) {
      unsigned char bytes[8];
      std::memcpy(bytes, &v, 8);
      std::reverse(bytes, bytes + 8);
      big.write(reinterpret_cast<const char*>(bytes), 8);
    }
  }
  PlyReader big(dir / "b.ply");
  ASSERT_TRUE(big.read(10, chunk));
  EXPECT_EQ(chunk.positions[0], Eigen::Vector3d(1, 2, -3.5));
}

TEST(Ply, CorruptFilesAreClearErrors) {
  testing::TempDir dir;
  PlyLayout layout;
  PlyPointWriter writer(dir / "t.ply", layout, 100);
  PointChunk chunk;
  chunk.resize(100, false, false, false);
  writer.write(chunk);
  writer.commit();
  fs::resize_file(dir / "t.ply", fs::file_size(dir / "t.ply") - 10);
  try {
    PlyReader reader(dir / "t.ply");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("t.ply: truncated: header announces 100 vertices"), std::string::npos)
        << e.what();
  }
  std::ofstream(dir / "n.ply") << "solid ascii stl\n";
  EXPECT_THROW(PlyReader(dir / "n.ply"), Error);
  std::ofstream(dir / "h.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n";
  EXPECT_THROW(PlyReader(dir / "h.ply"), Error);
}

// Found by fuzzing (fuzz/regressions/ply_reader): a colour or normal with one of its three
// properties missing, or a confidence without a label, once wrote into a chunk without room for it.
TEST(Ply, APartialColourNormalOrLabelGroupIsSkipped) {
  testing::TempDir dir;
  std::ofstream(dir / "p.ply") << "ply\nformat ascii 1.0\nelement vertex 2\n"
                                  "property float x\nproperty float y\nproperty float z\n"
                                  "property uchar red\nproperty uchar green\nproperty float nx\nproperty float ny\n"
                                  "property uchar confidence\nend_header\n"
                                  "1 2 3 10 20 0.5 0.5 200\n4 5 6 30 40 0 1 100\n";
  PlyReader reader(dir / "p.ply");
  EXPECT_FALSE(reader.hasColors());
  EXPECT_FALSE(reader.hasNormals());
  PointChunk chunk;
  ASSERT_TRUE(reader.read(100, chunk));
  ASSERT_EQ(chunk.size(), 2u);
  EXPECT_EQ(chunk.positions[1], Eigen::Vector3d(4, 5, 6));
  EXPECT_TRUE(chunk.colors.empty());
  EXPECT_TRUE(chunk.normals.empty());
  EXPECT_TRUE(chunk.confidences.empty());
}

// Found by fuzzing: a label beyond its type's range (or NaN) was cast as it was (undefined).
TEST(Ply, LabelsBeyondTheirRangeAreClamped) {
  testing::TempDir dir;
  std::ofstream(dir / "l.ply") << "ply\nformat ascii 1.0\nelement vertex 3\n"
                                  "property float x\nproperty float y\nproperty float z\n"
                                  "property float class\nproperty double building_id\nend_header\n"
                                  "0 0 0 300 1e20\n0 0 1 -4 -5\n0 0 2 nan nan\n";
  PlyReader reader(dir / "l.ply");
  PointChunk chunk;
  ASSERT_TRUE(reader.read(100, chunk));
  EXPECT_EQ(chunk.classes, (std::vector<std::uint8_t>{255, 0, 0}));
  EXPECT_EQ(chunk.building_ids, (std::vector<std::uint32_t>{4294967295u, 0, 0}));
}

}  // namespace
}  // namespace aerial_lift
