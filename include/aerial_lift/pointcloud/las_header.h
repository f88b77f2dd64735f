#pragma once
// The public header block and the variable length records (VLRs, LAS 1.4 EVLRs) of a LAS file:
// every field of LAS 1.0-1.4, read with validation against the file size, or encoded for writing.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/pointcloud/las_format.h"

namespace aerial_lift {

class BinaryReader;

struct LasHeader {
  std::uint16_t file_source_id = 0;   // LAS 1.0: reserved
  std::uint16_t global_encoding = 0;  // LAS 1.0-1.1: reserved
  std::array<std::uint8_t, 16> project_guid{};
  std::uint8_t version_major = 1;
  std::uint8_t version_minor = 4;
  std::string system_identifier;    // at most 32 characters
  std::string generating_software;  // at most 32 characters
  std::uint16_t creation_day_of_year = 0;
  std::uint16_t creation_year = 0;
  std::uint16_t header_size = kLasHeaderSize14;
  std::uint32_t point_data_offset = 0;
  std::uint32_t vlr_count = 0;
  std::uint8_t point_format = 0;  // 0-10, without LAZ's compression bits
  // LAZ: the point format byte's compression bit is set (LASzip writes bit 7) and the point data
  // is LAZ chunks ("laszip encoded" VLR) instead of records.
  bool laz_compressed = false;
  std::uint16_t point_record_length = 0;
  std::uint32_t legacy_point_count = 0;
  std::array<std::uint32_t, 5> legacy_points_by_return{};
  Eigen::Vector3d scale{1.0, 1.0, 1.0};
  Eigen::Vector3d offset{0.0, 0.0, 0.0};
  Eigen::Vector3d min{0.0, 0.0, 0.0};
  Eigen::Vector3d max{0.0, 0.0, 0.0};
  std::uint64_t waveform_data_offset = 0;            // LAS 1.3+
  std::uint64_t evlr_offset = 0;                     // LAS 1.4
  std::uint32_t evlr_count = 0;                      // LAS 1.4
  std::uint64_t point_count = 0;                     // LAS 1.4: the 64-bit count
  std::array<std::uint64_t, 15> points_by_return{};  // LAS 1.4

  bool atLeast(int major, int minor) const {
    return version_major > major || (version_major == major && version_minor >= minor);
  }
  // The number of point records: LAS 1.4's 64-bit count, the legacy count before 1.4.
  std::uint64_t pointCount() const;
  // Points by return number 1..15 (before LAS 1.4: the five legacy counts, the rest 0).
  std::array<std::uint64_t, 15> pointsByReturn() const;
};

struct LasVlr {
  std::string user_id;  // at most 16 characters, e.g. "LASF_Projection"
  std::uint16_t record_id = 0;
  std::string description;  // at most 32 characters
  std::vector<std::uint8_t> payload;
  bool extended = false;  // an EVLR (LAS 1.4, after the point data, 64-bit length)
};

// Reads the header from the start of `reader` and checks it against the file: signature, version,
// header size, offset to point data, point format and record length, the legacy and 64-bit point
// counts, and that the point records (and EVLRs) fit in the file (for LAZ, where the records are
// compressed: that the point data starts before its end). Leaves `reader` after the header.
LasHeader readLasHeader(BinaryReader& reader);

// Reads the VLR that starts at the reader's offset (its payload must end by `end`) or the EVLR.
LasVlr readLasVlr(BinaryReader& reader, bool extended, std::uint64_t end, const std::string& which);

// The header as `header_size` bytes, in the layout of its version (1.0-1.2, 1.3 or 1.4); the
// compression bit set for laz_compressed.
std::vector<std::uint8_t> encodeLasHeader(const LasHeader& header);
// A VLR (54-byte header, payload of at most 65535 bytes) or an EVLR (60-byte header).
std::vector<std::uint8_t> encodeLasVlr(const LasVlr& vlr);

}  // namespace aerial_lift
