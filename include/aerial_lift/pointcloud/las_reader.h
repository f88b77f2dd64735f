#pragma once
// Reads LAS 1.0-1.4 files (formats 0-10) and LAZ files (formats 0-3 and 6-8) chunk by chunk:
// header, (E)VLRs, CRS, Extra Bytes, every record field. Hand-written: Debian 12 has no LAS or LAZ
// library (no PDAL, libLAS, LASzip, laz-perf).

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/core/binary_reader.h"
#include "aerial_lift/pointcloud/las_extra_bytes.h"
#include "aerial_lift/pointcloud/las_format.h"
#include "aerial_lift/pointcloud/las_geotiff.h"
#include "aerial_lift/pointcloud/las_header.h"
#include "aerial_lift/pointcloud/point_source.h"

namespace aerial_lift {

// One point record, decoded; fields the format lacks are 0.
struct LasPointRecord {
  Eigen::Vector3d position{0.0, 0.0, 0.0};  // scale and offset applied
  std::uint16_t intensity = 0;
  std::uint8_t return_number = 0;
  std::uint8_t number_of_returns = 0;
  // Formats 0-5: the 5-bit class (the flags below hold bits 5-7); formats 6-10: the 8-bit class.
  std::uint8_t classification = 0;
  bool synthetic = false;
  bool key_point = false;
  bool withheld = false;
  bool overlap = false;              // formats 6-10
  std::uint8_t scanner_channel = 0;  // formats 6-10
  bool scan_direction = false;
  bool edge_of_flight_line = false;
  double scan_angle = 0.0;  // degrees (formats 0-5: the int8 rank; 6-10: int16 x 0.006)
  std::uint8_t user_data = 0;
  std::uint16_t point_source_id = 0;
  double gps_time = 0.0;
  std::array<std::uint16_t, 3> rgb{0, 0, 0};  // as stored (16-bit)
  std::uint16_t nir = 0;
  std::vector<std::uint8_t> extra_bytes;  // the bytes after the format's standard fields
};

struct LasCrs {
  std::string wkt;  // the "LASF_Projection" 2112 record (VLR or EVLR), empty if none
  std::optional<GeoTiffKeys> geotiff;  // the GeoTIFF keys, if the file has a key directory
  // From the GeoTIFF keys, else from the WKT's top-level AUTHORITY["EPSG", ...]; 0 when unknown.
  int epsg = 0;
};

class LazRecordReader;

class LasReader : public PointSource {
 public:
  // Opens and validates the file (header, VLRs, EVLRs, point data extent); Error "path: problem".
  explicit LasReader(std::filesystem::path path);
  ~LasReader() override;

  const std::filesystem::path& path() const { return reader_.path(); }
  const LasHeader& header() const { return header_; }
  const LasPointLayout& layout() const { return layout_; }
  // The VLRs in file order, then the EVLRs (extended = true).
  const std::vector<LasVlr>& vlrs() const { return vlrs_; }
  // The first (E)VLR with this user id and record id, or nullptr.
  const LasVlr* findVlr(const std::string& user_id, std::uint16_t record_id) const;
  const LasCrs& crs() const { return crs_; }
  // The LAZ decompressor of a compressed file (its parameters, chunks); nullptr for LAS.
  const LazRecordReader* laz() const { return laz_.get(); }
  const std::vector<LasExtraBytesField>& extraBytes() const { return extra_bytes_; }
  // Error "path: no extra bytes field \"name\"" when absent.
  const LasExtraBytesField& extraBytesField(const std::string& name) const;
  // Element `element` of the named extra-bytes field of `record`, scale and offset applied.
  double extraBytesValue(const LasPointRecord& record, const std::string& name,
                         int element = 0) const;

  // Replaces `records` with up to `max_records` next records; false once none are left.
  // readRecords() and read() advance the same position in the file.
  bool readRecords(std::size_t max_records, std::vector<LasPointRecord>& records);
  // The same position's next records as stored in a LAS file (header().point_record_length bytes
  // each; a LAZ file's decompressed).
  bool readRawRecords(std::size_t max_records, std::vector<std::uint8_t>& records);

  // PointSource: positions and colours. Colours go from 16 to 8 bits by a rule for the whole file:
  // if any channel of any point exceeds 255 (checked by one pass over the points before the first
  // chunk), every value is divided by 257 (rounded); otherwise the values are 8-bit already and
  // taken as they are. Normals are absent; classes stay empty since LAS codes are not class-table
  // ids (readRecords() gives them).
  std::uint64_t count() const override { return header_.pointCount(); }
  bool hasNormals() const override { return false; }
  bool hasColors() const override { return layout_.rgb >= 0; }
  bool read(std::size_t max_points, PointChunk& chunk) override;
  // read(), and the LAS classification code of each point (formats 0-5: the 5-bit class).
  bool read(std::size_t max_points, PointChunk& chunk, std::vector<std::uint8_t>& classifications);

 private:
  void readVlrs();
  void readEvlrs();
  void interpretVlrs();
  // The size of the next chunk of at most `max` points (Error for max = 0).
  std::size_t startChunk(std::size_t max) const;
  // The records of one block read.
  std::size_t blockRecords() const;
  // Reads up to `max` next records into buffer_; returns how many.
  std::size_t readBlock(std::size_t max);
  void decodeRecord(const std::uint8_t* bytes, LasPointRecord& record) const;
  bool colorsAreSixteenBit();
  bool readPoints(std::size_t max_points, PointChunk& chunk, std::vector<std::uint8_t>* classifications);

  BinaryReader reader_;
  LasHeader header_;
  LasPointLayout layout_;
  std::vector<LasVlr> vlrs_;
  LasCrs crs_;
  std::vector<LasExtraBytesField> extra_bytes_;
  std::uint64_t next_point_ = 0;
  std::vector<std::uint8_t> buffer_;
  std::optional<bool> sixteen_bit_colors_;
  std::unique_ptr<LazRecordReader> laz_;
};

}  // namespace aerial_lift
