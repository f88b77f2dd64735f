#pragma once
// Writes a point set as binary little-endian PLY (DESIGN.md §5) through PlyPointWriter: double x y
// z, uchar red green blue, uchar class, uint building_id, uchar confidence, CRS in the comments.

#include <cstdint>
#include <filesystem>
#include <memory>

#include "aerial_lift/exporters/point_writer.h"

namespace aerial_lift {

class AnnouncedPointSet;
class PlyPointWriter;

// Vertex properties: x y z (double, the output CRS); red green blue (uchar) when the set has
// colours; class (uchar, the class-table id), building_id (uint, 0 = none) and confidence (uchar,
// 0-255) when it has labels. Header comments, one line each:
//   comment software aerial_lift 0.1.0
//   comment crs EPSG:32650                 ("comment crs ENU" for local ENU)
//   comment crs_name WGS 84 / UTM zone 50N
//   comment crs_wkt PROJCS["WGS 84 / UTM zone 50N",...]
//   comment class 3 las_class 64 car       (one per class of the table, with labels)
// The LAS code of each class is in its comment rather than a second per-point property: the id
// is what the pipeline and gt/points.ply use, and the table maps it. The header records the count,
// so exactly description.count points must be written.
class PlyWriter : public PointWriter {
 public:
  PlyWriter();
  ~PlyWriter() override;

  void open(const std::filesystem::path& path, const PointSetDescription& description) override;
  void write(const PointChunk& chunk) override;
  void commit() override;

 private:
  std::filesystem::path path_;
  std::unique_ptr<AnnouncedPointSet> announced_;
  std::unique_ptr<PlyPointWriter> ply_;
  PointChunk block_;  // the part of a chunk being encoded
  std::uint64_t written_ = 0;
};

}  // namespace aerial_lift
