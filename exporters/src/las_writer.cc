// LAS 1.4 writer (ASPRS LAS 1.4 R15, point data record format 7), written by hand: Debian 12
// packages no LAS library (no PDAL, libLAS or LASzip). LAZ: the same records, compressed by
// LazRecordWriter.
#include "aerial_lift/exporters/las_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <limits>
#include <sstream>

#include "aerial_lift/pointcloud/las_extra_bytes.h"
#include "aerial_lift/exporters/copc_point_data.h"
#include "aerial_lift/pointcloud/las_format.h"
#include "aerial_lift/pointcloud/laz/laz_items.h"
#include "aerial_lift/scene/class_table.h"

namespace aerial_lift {
namespace {

constexpr int kPointFormat = 7;
constexpr int kExtraBytesSize = 5;  // building_id (uint32) + confidence (uint8)
constexpr int kLookupEntries = 256;
constexpr int kLookupEntrySize = 16;  // uint8 class + char[15] description
constexpr double kInverseScale = 1000.0;
constexpr std::size_t kBlockPoints = 65536;  // 2.7 MB of records

// Byte offsets in a format 7 record (LAS 1.4 R15 table 13), then our extra bytes.
constexpr int kReturns = 14, kClassification = 16, kPointSourceId = 20, kRgb = 30, kBuildingId = 36,
              kConfidence = 40;

LasVlr wktVlr(const std::string& wkt) {
  LasVlr vlr;
  vlr.user_id = "LASF_Projection";
  vlr.record_id = 2112;
  vlr.description = "OGC WKT1 coordinate system";
  vlr.payload.assign(wkt.begin(), wkt.end());
  vlr.payload.push_back(0);
  return vlr;
}

LasVlr extraBytesVlr() {
  LasExtraBytesField building;
  building.data_type = static_cast<std::uint8_t>(LasExtraBytesField::Scalar::UInt32);
  building.options = LasExtraBytesField::kNoData;
  building.name = "building_id";
  building.description = "building instance id, 0 = none";
  LasExtraBytesField confidence;
  confidence.data_type = static_cast<std::uint8_t>(LasExtraBytesField::Scalar::UInt8);
  confidence.name = "confidence";
  confidence.description = "label confidence 0-255";
  LasVlr vlr;
  vlr.user_id = "LASF_Spec";
  vlr.record_id = 4;
  vlr.description = "Extra Bytes Record";
  vlr.payload = encodeLasExtraBytes({building, confidence});
  return vlr;
}

LasVlr lazVlr(const LazParameters& parameters) {
  LasVlr vlr;
  vlr.user_id = LazParameters::kUserId;
  vlr.record_id = LazParameters::kRecordId;
  vlr.description = "aerial_lift (LASzip compatible)";
  vlr.payload = encodeLazVlr(parameters);
  return vlr;
}

LasVlr lookupVlr() {
  LasVlr vlr;
  vlr.user_id = "LASF_Spec";
  vlr.record_id = 0;
  vlr.description = "Classification Lookup";
  vlr.payload.assign(kLookupEntries * kLookupEntrySize, 0);
  return vlr;
}

std::string formatPoint(const Eigen::Vector3d& p) {
  std::ostringstream text;
  text.precision(15);
  text << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return text.str();
}

void setCreationDate(LasHeader& header) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  header.creation_day_of_year = static_cast<std::uint16_t>(utc.tm_yday + 1);
  header.creation_year = static_cast<std::uint16_t>(utc.tm_year + 1900);
}

}  // namespace

Error LasWriter::error(const std::string& problem) const { return fileError(path_, problem); }

void LasWriter::open(const std::filesystem::path& path, const PointSetDescription& description) {
  if (file_) throw fileError(path, "LasWriter::open called while " + path_.string() + " is open");
  path_ = path;
  labels_ = description.has_labels;
  colors_ = description.has_colors;
  if (labels_ && !description.classes)
    throw error("a labelled point set needs its class table to map classes to LAS codes");
  if (description.crs.wkt1.empty()) throw error("the point set has no CRS (WKT1) to record");
  const bool has_extent = !description.bounds.isEmpty();
  if (description.count > 0 && !has_extent)
    throw error("the point set description has no bounds to choose the LAS offsets from");

  las_codes_.fill(-1);
  ids_written_.fill(false);
  class_names_.assign(256, std::string());
  if (labels_)
    for (const ClassInfo& info : description.classes->classes())
      if (info.id >= 0 && info.id < 256) {
        las_codes_[info.id] = info.las_code;
        class_names_[info.id] = info.name;
      }

  header_ = LasHeader();
  header_.global_encoding = kLasGlobalEncodingWkt;
  header_.version_major = 1;
  header_.version_minor = 4;
  header_.system_identifier = "aerial_lift";
  header_.generating_software =
      (description.software.empty() ? std::string("aerial_lift " AERIAL_LIFT_VERSION)
                                    : description.software)
          .substr(0, 32);
  setCreationDate(header_);
  header_.header_size = kLasHeaderSize14;
  header_.point_format = kPointFormat;
  header_.point_record_length = static_cast<std::uint16_t>(lasPointLayout(kPointFormat).size +
                                                           (labels_ ? kExtraBytesSize : 0));
  header_.scale = Eigen::Vector3d::Constant(kScale);
  header_.offset = has_extent ? Eigen::Vector3d(description.bounds.min().array().floor())
                              : Eigen::Vector3d::Zero();
  if (has_extent) {
    const Eigen::Vector3d span = (description.bounds.max() - header_.offset) * kInverseScale;
    if (!(span.maxCoeff() < std::numeric_limits<std::int32_t>::max()))
      throw error("the points span " + formatPoint(description.bounds.sizes()) +
                  " m, more than LAS can hold at scale 0.001 (2147 km)");
  }

  std::vector<LasVlr> vlrs;
  const bool copc = compression_ == Compression::Copc;
  if (copc) vlrs.push_back(copcInfoVlr(CopcInfo()));  // first, as COPC wants; filled at commit()
  vlrs.push_back(wktVlr(description.crs.wkt1));
  if (labels_) {
    vlrs.push_back(extraBytesVlr());
    vlrs.push_back(lookupVlr());
  }
  const LazParameters laz = LazParameters::forPointFormat(
      kPointFormat, header_.point_record_length - lasPointLayout(kPointFormat).size,
      copc ? LazParameters::kVariableChunkSize : kLazChunkSize);
  header_.laz_compressed = compression_ != Compression::None;
  if (header_.laz_compressed) vlrs.push_back(lazVlr(laz));
  std::vector<std::uint8_t> encoded_vlrs;
  for (const LasVlr& vlr : vlrs) {
    std::vector<std::uint8_t> bytes;
    try {
      bytes = encodeLasVlr(vlr);
    } catch (const Error& e) {
      throw error(e.what());
    }
    if (vlr.user_id == "LASF_Spec" && vlr.record_id == 0)
      lookup_payload_offset_ = header_.header_size + encoded_vlrs.size() + kLasVlrHeaderSize;
    encoded_vlrs.insert(encoded_vlrs.end(), bytes.begin(), bytes.end());
  }
  header_.vlr_count = static_cast<std::uint32_t>(vlrs.size());
  header_.point_data_offset = static_cast<std::uint32_t>(header_.header_size + encoded_vlrs.size());

  written_ = 0;
  min_.fill(std::numeric_limits<std::int32_t>::max());
  max_.fill(std::numeric_limits<std::int32_t>::min());
  file_ = std::make_unique<AtomicFile>(path_);
  const std::vector<std::uint8_t> placeholder = encodeLasHeader(header_);
  file_->stream().write(reinterpret_cast<const char*>(placeholder.data()),
                        static_cast<std::streamsize>(placeholder.size()));
  file_->stream().write(reinterpret_cast<const char*>(encoded_vlrs.data()),
                        static_cast<std::streamsize>(encoded_vlrs.size()));
  laz_.reset();
  copc_records_.clear();
  if (compression_ == Compression::Laz) laz_ = std::make_unique<LazRecordWriter>(file_->stream(), laz);
}

void LasWriter::write(const PointChunk& chunk) {
  if (!file_)
    throw error("LasWriter::write needs an open file (not opened, committed, or a write failed)");
  const std::size_t n = chunk.size();
  try {
    if (colors_ && chunk.colors.size() != n) throw error("a chunk lacks the announced colours");
    if (labels_ && (chunk.classes.size() != n || chunk.building_ids.size() != n ||
                    chunk.confidences.size() != n))
      throw error("a chunk lacks the announced labels (classes, building ids, confidences)");
    // Blocks of a few MiB: encoded while in the CPU cache, then copied to the file in one call.
    for (std::size_t begin = 0; begin < n; begin += kBlockPoints) {
      const std::size_t end = std::min(n, begin + kBlockPoints);
      encode(chunk, begin, end);
      if (compression_ == Compression::Copc)
        copc_records_.insert(copc_records_.end(), buffer_.begin(), buffer_.end());
      else if (laz_)
        laz_->write(buffer_.data(), end - begin);
      else
        file_->stream().write(reinterpret_cast<const char*>(buffer_.data()),
                              static_cast<std::streamsize>(buffer_.size()));
      written_ += end - begin;
    }
  } catch (...) {
    // A failed write abandons the file: nothing will appear at the destination.
    laz_.reset();
    copc_records_ = {};
    file_.reset();
    throw;
  }
}

void LasWriter::encode(const PointChunk& chunk, std::size_t begin, std::size_t end) {
  const std::size_t length = header_.point_record_length;
  buffer_.resize((end - begin) * length);
  // The fields every record shares: return 1 of 1 (low nibble: number, high nibble: count) and
  // point source 1; everything else starts at 0.
  std::array<std::uint8_t, 64> shared{};
  shared[kReturns] = 0x11;
  storeLe<std::uint16_t>(shared.data() + kPointSourceId, 1);
  const double offset[3] = {header_.offset.x(), header_.offset.y(), header_.offset.z()};
  std::array<std::int32_t, 3> low = min_, high = max_;
  for (std::size_t i = begin; i < end; ++i) {
    std::uint8_t* b = buffer_.data() + (i - begin) * length;
    std::memcpy(b, shared.data(), length);
    const Eigen::Vector3d& p = chunk.positions[i];
    for (int a = 0; a < 3; ++a) {
      const double q = std::nearbyint((p[a] - offset[a]) * kInverseScale);
      if (!(q >= std::numeric_limits<std::int32_t>::min() &&
            q <= std::numeric_limits<std::int32_t>::max()))
        throw error("point " + std::to_string(written_ + i - begin) + " at " + formatPoint(p) +
                    " cannot be stored at scale 0.001 from offset " + formatPoint(header_.offset) +
                    " (outside the int32 range; does the description's bounds cover the points?)");
      const auto v = static_cast<std::int32_t>(q);
      storeLe(b + 4 * a, v);
      low[a] = std::min(low[a], v);
      high[a] = std::max(high[a], v);
    }
    if (colors_)
      for (int c = 0; c < 3; ++c)
        storeLe(b + kRgb + 2 * c, static_cast<std::uint16_t>(chunk.colors[i][c] * 257));
    if (labels_) {
      const std::uint8_t id = chunk.classes[i];
      if (las_codes_[id] < 0)
        throw error("point " + std::to_string(written_ + i - begin) + " has class id " +
                    std::to_string(id) + ", which is not in the class table");
      b[kClassification] = static_cast<std::uint8_t>(las_codes_[id]);
      ids_written_[id] = true;
      storeLe(b + kBuildingId, chunk.building_ids[i]);
      b[kConfidence] = chunk.confidences[i];
    }
  }
  min_ = low;
  max_ = high;
}

std::vector<std::uint8_t> LasWriter::classificationLookup() const {
  std::vector<std::string> names(kLookupEntries);
  for (int id = 0; id < 256; ++id) {
    if (!ids_written_[id]) continue;
    std::string& name = names[las_codes_[id]];
    name += (name.empty() ? "" : "/") + class_names_[id];
  }
  std::vector<std::uint8_t> payload(kLookupEntries * kLookupEntrySize, 0);
  for (int code = 0; code < kLookupEntries; ++code) {
    std::uint8_t* entry = payload.data() + code * kLookupEntrySize;
    entry[0] = static_cast<std::uint8_t>(code);
    storeFixedString(entry + 1, kLookupEntrySize - 1, names[code].substr(0, kLookupEntrySize - 1),
                     "class description");
  }
  return payload;
}

void LasWriter::commit() {
  if (!file_)
    throw error("LasWriter::commit needs an open file (not opened, committed, or a write failed)");
  header_.point_count = written_;
  header_.points_by_return = {};
  header_.points_by_return[0] = written_;
  for (int a = 0; a < 3; ++a) {
    header_.min[a] = written_ ? min_[a] * kScale + header_.offset[a] : 0.0;
    header_.max[a] = written_ ? max_[a] * kScale + header_.offset[a] : 0.0;
  }
  std::ofstream& out = file_->stream();
  if (laz_) {
    laz_->finish();
    laz_.reset();
  }
  if (compression_ == Compression::Copc) {
    const CopcPointData copc = writeCopcPointData(out, header_, copc_records_);
    copc_records_ = {};
    header_.evlr_offset = copc.hierarchy_evlr_offset;
    header_.evlr_count = 1;
    const std::vector<std::uint8_t> info = copcInfoVlr(copc.info).payload;
    out.seekp(static_cast<std::streamoff>(header_.header_size + kLasVlrHeaderSize));
    out.write(reinterpret_cast<const char*>(info.data()), static_cast<std::streamsize>(info.size()));
  }
  const std::vector<std::uint8_t> header = encodeLasHeader(header_);
  out.seekp(0);
  out.write(reinterpret_cast<const char*>(header.data()),
            static_cast<std::streamsize>(header.size()));
  if (labels_) {
    const std::vector<std::uint8_t> lookup = classificationLookup();
    out.seekp(static_cast<std::streamoff>(lookup_payload_offset_));
    out.write(reinterpret_cast<const char*>(lookup.data()),
              static_cast<std::streamsize>(lookup.size()));
  }
  file_->commit();
  file_.reset();
}

}  // namespace aerial_lift
