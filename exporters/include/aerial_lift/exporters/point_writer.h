#pragma once
// The writer side of the point pipeline (PDAL's writer stage): open with a description of the whole
// set, write chunks, commit. Nothing appears at `path` until commit() succeeds; a writer destroyed
// without commit() leaves no file behind.

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <string>

#include "aerial_lift/geo/crs.h"
#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

class ClassTable;

struct PointSetDescription {
  std::uint64_t count = 0;        // points that will be written
  Eigen::AlignedBox3d bounds;     // of the positions, in the output CRS
  bool has_colors = false;        // chunks carry colors
  bool has_labels = false;        // chunks carry classes, building_ids and confidences
  Crs crs;                        // CRS of the positions
  const ClassTable* classes = nullptr;  // names and LAS codes of the class ids (required with labels)
  std::string software;           // "aerial_lift <version>"
};

class PointWriter {
 public:
  virtual ~PointWriter() = default;
  virtual void open(const std::filesystem::path& path, const PointSetDescription& description) = 0;
  virtual void write(const PointChunk& chunk) = 0;
  virtual void commit() = 0;
};

}  // namespace aerial_lift
