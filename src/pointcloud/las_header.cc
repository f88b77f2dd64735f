// LAS public header block and VLRs (LAS 1.0-1.4 R15), read and written by hand: Debian 12 packages
// no LAS library (no PDAL, libLAS or LASzip).
#include "aerial_lift/pointcloud/las_header.h"

#include <cmath>
#include <limits>

#include "aerial_lift/core/binary_reader.h"

namespace aerial_lift {
namespace {

std::string versionText(const LasHeader& h) {
  return std::to_string(h.version_major) + "." + std::to_string(h.version_minor);
}

std::size_t standardHeaderSize(const LasHeader& h) {
  if (h.atLeast(1, 4)) return kLasHeaderSize14;
  if (h.atLeast(1, 3)) return kLasHeaderSize13;
  return kLasHeaderSize10;
}

void decodeBase(const std::uint8_t* b, LasHeader& h) {
  h.file_source_id = loadLe<std::uint16_t>(b + 4);
  h.global_encoding = loadLe<std::uint16_t>(b + 6);
  std::memcpy(h.project_guid.data(), b + 8, 16);
  h.version_major = b[24];
  h.version_minor = b[25];
  h.system_identifier = loadFixedString(b + 26, 32);
  h.generating_software = loadFixedString(b + 58, 32);
  h.creation_day_of_year = loadLe<std::uint16_t>(b + 90);
  h.creation_year = loadLe<std::uint16_t>(b + 92);
  h.header_size = loadLe<std::uint16_t>(b + 94);
  h.point_data_offset = loadLe<std::uint32_t>(b + 96);
  h.vlr_count = loadLe<std::uint32_t>(b + 100);
  h.point_format = b[104] & static_cast<std::uint8_t>(~kLasCompressionBits);
  h.laz_compressed = (b[104] & kLasCompressionBits) != 0;
  h.point_record_length = loadLe<std::uint16_t>(b + 105);
  h.legacy_point_count = loadLe<std::uint32_t>(b + 107);
  for (int r = 0; r < 5; ++r) h.legacy_points_by_return[r] = loadLe<std::uint32_t>(b + 111 + 4 * r);
  for (int a = 0; a < 3; ++a) {
    h.scale[a] = loadLe<double>(b + 131 + 8 * a);
    h.offset[a] = loadLe<double>(b + 155 + 8 * a);
    h.max[a] = loadLe<double>(b + 179 + 16 * a);
    h.min[a] = loadLe<double>(b + 187 + 16 * a);
  }
}

void decodeExtension(const std::uint8_t* b, LasHeader& h) {
  if (h.atLeast(1, 3)) h.waveform_data_offset = loadLe<std::uint64_t>(b + 227);
  if (!h.atLeast(1, 4)) return;
  h.evlr_offset = loadLe<std::uint64_t>(b + 235);
  h.evlr_count = loadLe<std::uint32_t>(b + 243);
  h.point_count = loadLe<std::uint64_t>(b + 247);
  for (int r = 0; r < 15; ++r) h.points_by_return[r] = loadLe<std::uint64_t>(b + 255 + 8 * r);
}

void checkVersionAndSizes(const BinaryReader& reader, const LasHeader& h) {
  if (h.version_major != 1 || h.version_minor > 4)
    throw reader.error("unsupported LAS version " + versionText(h) + " (LAS 1.0 to 1.4 are read)");
  if (h.header_size < standardHeaderSize(h))
    throw reader.error("header size " + std::to_string(h.header_size) + " is too small for LAS " +
                       versionText(h) + " (" + std::to_string(standardHeaderSize(h)) + " bytes)");
  if (h.header_size > reader.size())
    throw reader.error("truncated: header size " + std::to_string(h.header_size) +
                       " exceeds the file size (" + std::to_string(reader.size()) + " bytes)");
  if (h.point_data_offset < h.header_size)
    throw reader.error("offset to point data " + std::to_string(h.point_data_offset) +
                       " lies inside the header (" + std::to_string(h.header_size) + " bytes)");
  if (h.point_data_offset > reader.size())
    throw reader.error("truncated: offset to point data " + std::to_string(h.point_data_offset) +
                       " is past the end of the file (" + std::to_string(reader.size()) +
                       " bytes)");
  const std::uint64_t vlr_space = h.point_data_offset - h.header_size;
  if (h.vlr_count > vlr_space / kLasVlrHeaderSize)
    throw reader.error("the header announces " + std::to_string(h.vlr_count) + " VLRs but only " +
                       std::to_string(vlr_space) +
                       " bytes lie between the header and the point data (" +
                       std::to_string(kLasVlrHeaderSize) + " bytes per VLR at least)");
}

void checkPointFormat(const BinaryReader& reader, const LasHeader& h) {
  if (h.point_format > 10)
    throw reader.error("unknown point data record format " + std::to_string(h.point_format) +
                       " (0-10)");
  if (h.point_format >= 6 && !h.atLeast(1, 4))
    throw reader.error("point data record format " + std::to_string(h.point_format) +
                       " needs LAS 1.4, the file is LAS " + versionText(h));
  const int needed = lasPointLayout(h.point_format).size;
  if (h.point_record_length < needed)
    throw reader.error("point record length " + std::to_string(h.point_record_length) +
                       " is shorter than point format " + std::to_string(h.point_format) +
                       " needs (" + std::to_string(needed) + " bytes)");
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(h.scale[a]) || h.scale[a] == 0.0 || !std::isfinite(h.offset[a]))
      throw reader.error("invalid scale factor or offset on axis " + std::string(1, "xyz"[a]));
}

void checkCountsAndExtents(const BinaryReader& reader, const LasHeader& h) {
  if (h.atLeast(1, 4) && h.legacy_point_count != 0 && h.legacy_point_count != h.point_count)
    throw reader.error("legacy point count " + std::to_string(h.legacy_point_count) +
                       " disagrees with the LAS 1.4 point count " + std::to_string(h.point_count));
  std::uint64_t data_end = reader.size();
  if (h.evlr_count > 0) {
    if (h.evlr_offset < h.point_data_offset || h.evlr_offset > reader.size())
      throw reader.error("offset to the first EVLR " + std::to_string(h.evlr_offset) +
                         " is before the point data (" + std::to_string(h.point_data_offset) +
                         ") or past the end of the file (" + std::to_string(reader.size()) +
                         " bytes)");
    if (h.evlr_count > (reader.size() - h.evlr_offset) / kLasEvlrHeaderSize)
      throw reader.error("truncated: the header announces " + std::to_string(h.evlr_count) +
                         " EVLRs but only " + std::to_string(reader.size() - h.evlr_offset) +
                         " bytes follow their offset");
    data_end = h.evlr_offset;
  }
  const std::uint64_t available = data_end - h.point_data_offset;
  const std::uint64_t count = h.pointCount();
  if (h.laz_compressed) {
    // The chunk table, checked by the LAZ reader, says where the compressed points lie.
    if (count > 0 && available < sizeof(std::int64_t))
      throw reader.error("truncated: no room for the LAZ chunk table offset after byte " +
                         std::to_string(h.point_data_offset));
    return;
  }
  if (count > available / h.point_record_length)
    throw reader.error("truncated: the header announces " + std::to_string(count) + " points of " +
                       std::to_string(h.point_record_length) + " bytes but the file holds " +
                       std::to_string(available / h.point_record_length));
}

}  // namespace

std::uint64_t LasHeader::pointCount() const {
  return atLeast(1, 4) ? point_count : legacy_point_count;
}

std::array<std::uint64_t, 15> LasHeader::pointsByReturn() const {
  if (atLeast(1, 4)) return points_by_return;
  std::array<std::uint64_t, 15> counts{};
  for (int r = 0; r < 5; ++r) counts[r] = legacy_points_by_return[r];
  return counts;
}

LasHeader readLasHeader(BinaryReader& reader) {
  reader.seek(0);
  if (reader.size() >= 4) {
    char signature[4];
    reader.readBytes(signature, 4, "file signature");
    if (std::memcmp(signature, "LASF", 4) != 0)
      throw reader.error("not a LAS file (the signature is not \"LASF\")");
  }
  if (reader.size() < kLasHeaderSize10)
    throw reader.error("truncated: " + std::to_string(reader.size()) +
                       " bytes cannot hold a LAS header (" + std::to_string(kLasHeaderSize10) +
                       " bytes)");
  std::array<std::uint8_t, kLasHeaderSize14> bytes{};
  reader.seek(0);
  reader.readBytes(bytes.data(), kLasHeaderSize10, "LAS header");
  LasHeader header;
  decodeBase(bytes.data(), header);
  checkVersionAndSizes(reader, header);
  const std::size_t standard = standardHeaderSize(header);
  reader.readBytes(bytes.data() + kLasHeaderSize10, standard - kLasHeaderSize10, "LAS header");
  decodeExtension(bytes.data(), header);
  checkPointFormat(reader, header);
  checkCountsAndExtents(reader, header);
  reader.seek(header.header_size);
  return header;
}

LasVlr readLasVlr(BinaryReader& reader, bool extended, std::uint64_t end,
                  const std::string& which) {
  const std::uint64_t header_size = extended ? kLasEvlrHeaderSize : kLasVlrHeaderSize;
  const std::uint64_t start = reader.offset();
  if (start > end || end - start < header_size)
    throw reader.error(which + " at byte " + std::to_string(start) + " overruns " +
                       (extended ? "the end of the file" : "the offset to point data") + " (" +
                       std::to_string(end) + ")");
  std::array<std::uint8_t, kLasEvlrHeaderSize> b{};
  reader.readBytes(b.data(), header_size, which.c_str());
  LasVlr vlr;
  vlr.extended = extended;
  vlr.user_id = loadFixedString(b.data() + 2, 16);
  vlr.record_id = loadLe<std::uint16_t>(b.data() + 18);
  const std::uint64_t length =
      extended ? loadLe<std::uint64_t>(b.data() + 20) : loadLe<std::uint16_t>(b.data() + 20);
  vlr.description = loadFixedString(b.data() + (extended ? 28 : 22), 32);
  if (length > end - reader.offset())
    throw reader.error(which + " (" + vlr.user_id + " " + std::to_string(vlr.record_id) +
                       ") claims " + std::to_string(length) + " bytes, past " +
                       (extended ? "the end of the file" : "the offset to point data") + " (" +
                       std::to_string(end) + ")");
  vlr.payload.resize(length);
  reader.readBytes(vlr.payload.data(), length, which.c_str());
  return vlr;
}

std::vector<std::uint8_t> encodeLasHeader(const LasHeader& h) {
  const std::size_t standard = standardHeaderSize(h);
  if (h.header_size < standard)
    throw Error("LAS " + versionText(h) + " header needs " + std::to_string(standard) + " bytes");
  std::vector<std::uint8_t> bytes(h.header_size, 0);
  std::uint8_t* b = bytes.data();
  std::memcpy(b, "LASF", 4);
  storeLe(b + 4, h.file_source_id);
  storeLe(b + 6, h.global_encoding);
  std::memcpy(b + 8, h.project_guid.data(), 16);
  b[24] = h.version_major;
  b[25] = h.version_minor;
  storeFixedString(b + 26, 32, h.system_identifier, "system identifier");
  storeFixedString(b + 58, 32, h.generating_software, "generating software");
  storeLe(b + 90, h.creation_day_of_year);
  storeLe(b + 92, h.creation_year);
  storeLe(b + 94, h.header_size);
  storeLe(b + 96, h.point_data_offset);
  storeLe(b + 100, h.vlr_count);
  b[104] = static_cast<std::uint8_t>(h.point_format | (h.laz_compressed ? 0x80 : 0));
  storeLe(b + 105, h.point_record_length);
  storeLe(b + 107, h.legacy_point_count);
  for (int r = 0; r < 5; ++r) storeLe(b + 111 + 4 * r, h.legacy_points_by_return[r]);
  for (int a = 0; a < 3; ++a) {
    storeLe(b + 131 + 8 * a, h.scale[a]);
    storeLe(b + 155 + 8 * a, h.offset[a]);
    storeLe(b + 179 + 16 * a, h.max[a]);
    storeLe(b + 187 + 16 * a, h.min[a]);
  }
  if (h.atLeast(1, 3)) storeLe(b + 227, h.waveform_data_offset);
  if (h.atLeast(1, 4)) {
    storeLe(b + 235, h.evlr_offset);
    storeLe(b + 243, h.evlr_count);
    storeLe(b + 247, h.point_count);
    for (int r = 0; r < 15; ++r) storeLe(b + 255 + 8 * r, h.points_by_return[r]);
  }
  return bytes;
}

std::vector<std::uint8_t> encodeLasVlr(const LasVlr& vlr) {
  const std::size_t header_size = vlr.extended ? kLasEvlrHeaderSize : kLasVlrHeaderSize;
  if (!vlr.extended && vlr.payload.size() > std::numeric_limits<std::uint16_t>::max())
    throw Error("LAS VLR " + vlr.user_id + " " + std::to_string(vlr.record_id) + " holds " +
                std::to_string(vlr.payload.size()) + " bytes, more than a VLR can (65535)");
  std::vector<std::uint8_t> bytes(header_size + vlr.payload.size(), 0);
  std::uint8_t* b = bytes.data();
  storeFixedString(b + 2, 16, vlr.user_id, "VLR user id");
  storeLe(b + 18, vlr.record_id);
  if (vlr.extended) {
    storeLe(b + 20, static_cast<std::uint64_t>(vlr.payload.size()));
    storeFixedString(b + 28, 32, vlr.description, "VLR description");
  } else {
    storeLe(b + 20, static_cast<std::uint16_t>(vlr.payload.size()));
    storeFixedString(b + 22, 32, vlr.description, "VLR description");
  }
  if (!vlr.payload.empty()) std::memcpy(b + header_size, vlr.payload.data(), vlr.payload.size());
  return bytes;
}

}  // namespace aerial_lift
