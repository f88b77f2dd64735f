#pragma once
// Writes a point set as LAS 1.4 point format 7 with CRS, Extra Bytes and Classification Lookup
// (DESIGN.md §5), or the same as LAZ (LASzip-compatible, chunks of 50 000 points) or as COPC (LAZ
// in octree nodes; the points are held until commit() to build the octree). Hand-written: Debian
// 12 has no LAS, LAZ or COPC library (no PDAL, libLAS, LASzip).

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/exporters/point_writer.h"
#include "aerial_lift/pointcloud/las_header.h"
#include "aerial_lift/pointcloud/laz/laz_record_writer.h"

namespace aerial_lift {

// Every point: intensity 0, return 1 of 1, scan angle 0, user data 0, point source id 1, GPS time
// 0, RGB = 8-bit colour x 257 (0 without colours). With labels, the class id is stored as its LAS
// code (ClassTable::info(id).las_code) and each record carries the extra bytes building_id (uint32,
// 0 = none) and confidence (uint8); without labels the classification is 0 ("never classified")
// and there are no extra bytes. Offsets: the minimum of description.bounds rounded down to the
// metre on each axis. The header (counts, bounds of the written points) and the lookup are filled
// in at commit(); the header counts are those of the points actually written.
class LasWriter : public PointWriter {
 public:
  static constexpr double kScale = 0.001;
  static constexpr std::uint32_t kLazChunkSize = 50000;

  enum class Compression { None, Laz, Copc };
  explicit LasWriter(Compression compression = Compression::None) : compression_(compression) {}

  void open(const std::filesystem::path& path, const PointSetDescription& description) override;
  void write(const PointChunk& chunk) override;
  void commit() override;

  // The offsets open() chose.
  const Eigen::Vector3d& offset() const { return header_.offset; }

 private:
  // Encodes the records of the chunk's points [begin, end) into buffer_.
  void encode(const PointChunk& chunk, std::size_t begin, std::size_t end);
  std::vector<std::uint8_t> classificationLookup() const;
  Error error(const std::string& problem) const;

  Compression compression_;
  std::filesystem::path path_;
  std::unique_ptr<AtomicFile> file_;
  std::unique_ptr<LazRecordWriter> laz_;  // while a LAZ file is open
  std::vector<std::uint8_t> copc_records_;  // every record of a COPC file, until commit()
  LasHeader header_;
  bool labels_ = false;
  bool colors_ = false;
  std::vector<std::string> class_names_;  // by class id
  std::array<int, 256> las_codes_{};      // by class id; -1: not in the class table
  std::array<bool, 256> ids_written_{};   // class ids seen in the points
  std::uint64_t lookup_payload_offset_ = 0;
  std::uint64_t written_ = 0;
  std::array<std::int32_t, 3> min_{};
  std::array<std::int32_t, 3> max_{};
  std::vector<std::uint8_t> buffer_;
};

}  // namespace aerial_lift
