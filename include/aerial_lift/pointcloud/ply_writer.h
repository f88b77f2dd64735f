#pragma once
// Writes point clouds as binary little-endian PLY with a chosen vertex layout: the scene formats
// (COLMAP fused.ply: float x y z nx ny nz uchar red green blue; gt/points.ply: float x y z uchar class
// uint building_id) and the labelled export (double x y z, colour, class, building_id). Written to a
// temporary file and renamed on commit(). The header needs the point count up front.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

struct PlyLayout {
  bool double_positions = false;
  bool normals = false;
  bool colors = false;
  bool classes = false;
  bool building_ids = false;
  bool confidences = false;
};

class PlyPointWriter {
 public:
  PlyPointWriter(const std::filesystem::path& path, const PlyLayout& layout, std::uint64_t count,
                 const std::vector<std::string>& comments = {});
  // Chunks must carry every attribute of the layout.
  void write(const PointChunk& chunk);
  // Checks that exactly `count` points were written, then renames into place.
  void commit();

 private:
  std::unique_ptr<AtomicFile> file_;
  PlyLayout layout_;
  std::uint64_t expected_ = 0;
  std::uint64_t written_ = 0;
  std::vector<char> buffer_;
};

}  // namespace aerial_lift
