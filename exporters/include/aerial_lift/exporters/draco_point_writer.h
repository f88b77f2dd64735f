#pragma once
// Writes a point set as a Draco point cloud (DESIGN.md §5): float32 positions relative to a local
// origin recorded in the metadata with the CRS, colour, and the labels as generic attributes.

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "aerial_lift/exporters/point_writer.h"
#include "aerial_lift/scene/class_table.h"

namespace draco {
class PointCloud;
}

namespace aerial_lift {

class AnnouncedPointSet;
class AtomicFile;

// Attributes: POSITION (float32 x 3, relative to the origin, quantised to keep the error within
// position_max_error_m: <= 0.42 mm over a 1 km extent, <= 1 mm up to 4 km); COLOR (uint8 x 3,
// normalised) with colours; with labels three GENERIC attributes whose attribute metadata "name"
// is "class" (uint8, the class-table id; its metadata also holds class_<id> = name and
// las_class_<id> = LAS code for every class), "building_id" (uint32, 0 = none) and "confidence"
// (uint8, 0-255), each with a "description" too. Geometry metadata: origin_x, origin_y, origin_z
// (double; the minimum of description.bounds rounded down to the metre), crs ("EPSG:32650" or
// "ENU"), crs_epsg (int, 0 for ENU), crs_name, crs_wkt (WKT1), software (strings),
// position_quantization_bits (int), position_max_error_m (double, the bound on the error).
// Decoders add the origin back: x = origin_x + POSITION.x. The kd-tree encoding reorders the points
// (all attributes together). An empty set gives a cloud with the metadata and no attribute (Draco
// decoders reject attributes without values).
//
// Memory: Draco encodes the whole cloud at once, so the writer keeps every point (20 bytes each
// with colours and labels) and the encoder needs about 3 times that again at commit(): about 85
// bytes a point at the peak (0.84 GB for 10 M points, `bench export`). description.count points
// are allocated at open() and exactly that many must be written; open() refuses a set for which
// the memory available (availableMemoryBytes) is too little, before it writes anything.
class DracoWriter : public PointWriter {
 public:
  DracoWriter();
  ~DracoWriter() override;

  void open(const std::filesystem::path& path, const PointSetDescription& description) override;
  void write(const PointChunk& chunk) override;
  void commit() override;

  // The origin open() chose.
  const Eigen::Vector3d& origin() const { return origin_; }

 private:
  std::filesystem::path path_;
  std::unique_ptr<AtomicFile> file_;
  std::unique_ptr<AnnouncedPointSet> announced_;
  std::unique_ptr<draco::PointCloud> cloud_;
  Crs crs_;
  std::string software_;
  std::vector<ClassInfo> classes_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  int position_ = -1, color_ = -1, class_ = -1, building_id_ = -1, confidence_ = -1;
  std::uint64_t written_ = 0;
  Eigen::AlignedBox3d relative_bounds_;  // of the float32 positions written
};

// The check DracoWriter::open makes: throws fileError(path, ...) with the memory a Draco cloud of
// `points` needs at its peak when that is more than `available` bytes.
void requireMemoryForDraco(const std::filesystem::path& path, std::uint64_t points, std::uint64_t available);

}  // namespace aerial_lift
