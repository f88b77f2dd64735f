// LAS 1.0-1.4 reader (ASPRS LAS 1.4 R15 specification), written by hand: Debian 12 packages no LAS
// library (no PDAL, libLAS or LASzip). LAZ point data goes through LazRecordReader.
#include "aerial_lift/pointcloud/las_reader.h"

#include <algorithm>
#include <cctype>

#include "aerial_lift/pointcloud/laz/laz_record_reader.h"

namespace aerial_lift {
namespace {

constexpr const char* kProjectionUserId = "LASF_Projection";
constexpr const char* kSpecUserId = "LASF_Spec";
constexpr std::uint16_t kWktRecord = 2112;
constexpr std::uint16_t kGeoKeyDirectoryRecord = 34735;
constexpr std::uint16_t kGeoDoubleParamsRecord = 34736;
constexpr std::uint16_t kGeoAsciiParamsRecord = 34737;
constexpr std::uint16_t kExtraBytesRecord = 4;
// Records are read from the file in blocks of this many (a few MiB); LAZ in blocks of several
// chunks, which are decompressed side by side.
constexpr std::size_t kBlockRecords = 65536;
constexpr std::size_t kLazBlockRecords = 8 * 50000;

std::string textOf(const std::vector<std::uint8_t>& payload) {
  const auto end = std::find(payload.begin(), payload.end(), std::uint8_t{0});
  return std::string(payload.begin(), end);
}

std::string unquote(std::string text) {
  const auto blank = [](unsigned char c) { return std::isspace(c) || c == '"'; };
  while (!text.empty() && blank(text.front())) text.erase(text.begin());
  while (!text.empty() && blank(text.back())) text.pop_back();
  return text;
}

// The EPSG code of the WKT's own AUTHORITY (WKT1) or ID (WKT2) element, the one directly inside
// its outermost element; 0 when there is none.
int wktEpsg(const std::string& wkt) {
  int depth = 0;
  int epsg = 0;
  std::string word;
  for (std::size_t i = 0; i < wkt.size(); ++i) {
    const char c = wkt[i];
    if (c == '"') {
      const std::size_t close = wkt.find('"', i + 1);
      if (close == std::string::npos) return 0;
      i = close;
      word.clear();
    } else if (c == '[' || c == '(') {
      if (depth == 1 && (word == "AUTHORITY" || word == "ID")) {
        const std::size_t close = wkt.find_first_of("])", i + 1);
        if (close == std::string::npos) return 0;
        const std::string content = wkt.substr(i + 1, close - i - 1);
        const std::size_t comma = content.find(',');
        if (comma != std::string::npos && unquote(content.substr(0, comma)) == "EPSG") {
          const std::string code = unquote(content.substr(comma + 1));
          if (!code.empty() && code.size() < 10 &&
              std::all_of(code.begin(), code.end(),
                          [](unsigned char d) { return std::isdigit(d); }))
            epsg = std::stoi(code);
        }
      }
      ++depth;
      word.clear();
    } else if (c == ']' || c == ')') {
      --depth;
      word.clear();
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      word.push_back(c);
    } else {
      word.clear();
    }
  }
  return epsg;
}

std::uint8_t toEightBit(std::uint16_t value, bool sixteen_bit) {
  return static_cast<std::uint8_t>(sixteen_bit ? (value + 128u) / 257u : value);
}

}  // namespace

LasReader::LasReader(std::filesystem::path path) : reader_(std::move(path)) {
  header_ = readLasHeader(reader_);
  layout_ = lasPointLayout(header_.point_format);
  readVlrs();
  readEvlrs();
  interpretVlrs();
  if (header_.laz_compressed) laz_ = std::make_unique<LazRecordReader>(reader_, header_, vlrs_);
}

LasReader::~LasReader() = default;

void LasReader::readVlrs() {
  reader_.seek(header_.header_size);
  for (std::uint32_t i = 0; i < header_.vlr_count; ++i)
    vlrs_.push_back(
        readLasVlr(reader_, false, header_.point_data_offset,
                   "VLR " + std::to_string(i + 1) + " of " + std::to_string(header_.vlr_count)));
}

void LasReader::readEvlrs() {
  if (!header_.atLeast(1, 4) || header_.evlr_count == 0) return;
  reader_.seek(header_.evlr_offset);
  for (std::uint32_t i = 0; i < header_.evlr_count; ++i)
    vlrs_.push_back(
        readLasVlr(reader_, true, reader_.size(),
                   "EVLR " + std::to_string(i + 1) + " of " + std::to_string(header_.evlr_count)));
}

void LasReader::interpretVlrs() {
  const std::string where = path().string();
  if (const LasVlr* wkt = findVlr(kProjectionUserId, kWktRecord)) crs_.wkt = textOf(wkt->payload);
  if (const LasVlr* directory = findVlr(kProjectionUserId, kGeoKeyDirectoryRecord)) {
    const LasVlr* doubles = findVlr(kProjectionUserId, kGeoDoubleParamsRecord);
    const LasVlr* ascii = findVlr(kProjectionUserId, kGeoAsciiParamsRecord);
    crs_.geotiff = parseGeoTiffKeys(directory->payload,
                                    doubles ? doubles->payload : std::vector<std::uint8_t>{},
                                    ascii ? ascii->payload : std::vector<std::uint8_t>{}, where);
  }
  crs_.epsg = crs_.geotiff ? crs_.geotiff->epsg() : 0;
  if (crs_.epsg == 0) crs_.epsg = wktEpsg(crs_.wkt);

  if (const LasVlr* extra = findVlr(kSpecUserId, kExtraBytesRecord)) {
    extra_bytes_ = parseLasExtraBytes(extra->payload, where);
    std::size_t described = 0;
    for (const auto& field : extra_bytes_) described += field.size();
    const std::size_t available = header_.point_record_length - layout_.size;
    if (described > available)
      throw reader_.error("the Extra Bytes VLR describes " + std::to_string(described) +
                          " bytes per point but the records hold " + std::to_string(available));
  }
}

const LasVlr* LasReader::findVlr(const std::string& user_id, std::uint16_t record_id) const {
  for (const LasVlr& vlr : vlrs_)
    if (vlr.user_id == user_id && vlr.record_id == record_id) return &vlr;
  return nullptr;
}

const LasExtraBytesField& LasReader::extraBytesField(const std::string& name) const {
  for (const auto& field : extra_bytes_)
    if (field.name == name) return field;
  throw reader_.error("no extra bytes field \"" + name + "\"");
}

double LasReader::extraBytesValue(const LasPointRecord& record, const std::string& name,
                                  int element) const {
  const LasExtraBytesField& field = extraBytesField(name);
  if (record.extra_bytes.size() < field.byte_offset + field.size())
    throw reader_.error("record has no room for extra bytes field \"" + name + "\"");
  try {
    return field.value(record.extra_bytes.data(), element);
  } catch (const Error& e) {
    throw reader_.error(e.what());
  }
}

std::size_t LasReader::blockRecords() const { return laz_ ? kLazBlockRecords : kBlockRecords; }

std::size_t LasReader::readBlock(std::size_t max) {
  const std::uint64_t left = count() - next_point_;
  const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(max, left));
  if (n == 0) return 0;
  const std::size_t length = header_.point_record_length;
  buffer_.resize(n * length);
  if (laz_) {
    laz_->read(next_point_, n, buffer_.data());
  } else {
    reader_.seek(header_.point_data_offset + next_point_ * length);
    reader_.readBytes(buffer_.data(), buffer_.size(), "point records");
  }
  next_point_ += n;
  return n;
}

void LasReader::decodeRecord(const std::uint8_t* b, LasPointRecord& r) const {
  const bool extended = layout_.extended;
  const std::size_t length = header_.point_record_length;
  for (int a = 0; a < 3; ++a)
    r.position[a] = loadLe<std::int32_t>(b + 4 * a) * header_.scale[a] + header_.offset[a];
  r.intensity = loadLe<std::uint16_t>(b + 12);
  if (extended) {
    r.return_number = b[14] & 0x0F;
    r.number_of_returns = b[14] >> 4;
    r.synthetic = b[15] & 0x01;
    r.key_point = b[15] & 0x02;
    r.withheld = b[15] & 0x04;
    r.overlap = b[15] & 0x08;
    r.scanner_channel = (b[15] >> 4) & 0x03;
    r.scan_direction = b[15] & 0x40;
    r.edge_of_flight_line = b[15] & 0x80;
    r.classification = b[16];
    r.user_data = b[17];
    r.scan_angle = loadLe<std::int16_t>(b + 18) * 0.006;
    r.point_source_id = loadLe<std::uint16_t>(b + 20);
  } else {
    r.return_number = b[14] & 0x07;
    r.number_of_returns = (b[14] >> 3) & 0x07;
    r.scan_direction = b[14] & 0x40;
    r.edge_of_flight_line = b[14] & 0x80;
    r.classification = b[15] & 0x1F;
    r.synthetic = b[15] & 0x20;
    r.key_point = b[15] & 0x40;
    r.withheld = b[15] & 0x80;
    r.overlap = false;
    r.scanner_channel = 0;
    r.scan_angle = static_cast<std::int8_t>(b[16]);
    r.user_data = b[17];
    r.point_source_id = loadLe<std::uint16_t>(b + 18);
  }
  r.gps_time = layout_.gps_time >= 0 ? loadLe<double>(b + layout_.gps_time) : 0.0;
  for (int c = 0; c < 3; ++c)
    r.rgb[c] = layout_.rgb >= 0 ? loadLe<std::uint16_t>(b + layout_.rgb + 2 * c) : 0;
  r.nir = layout_.nir >= 0 ? loadLe<std::uint16_t>(b + layout_.nir) : 0;
  r.extra_bytes.assign(b + layout_.size, b + length);
}

std::size_t LasReader::startChunk(std::size_t max) const {
  if (max == 0) throw Error("LasReader: a chunk of 0 points was asked for");
  return static_cast<std::size_t>(std::min<std::uint64_t>(max, count() - next_point_));
}

bool LasReader::readRecords(std::size_t max_records, std::vector<LasPointRecord>& records) {
  records.resize(startChunk(max_records));
  const std::size_t length = header_.point_record_length;
  for (std::size_t done = 0; done < records.size();) {
    const std::size_t n = readBlock(std::min(blockRecords(), records.size() - done));
    for (std::size_t i = 0; i < n; ++i)
      decodeRecord(buffer_.data() + i * length, records[done + i]);
    done += n;
  }
  return !records.empty();
}

bool LasReader::readRawRecords(std::size_t max_records, std::vector<std::uint8_t>& records) {
  const std::size_t n = readBlock(startChunk(max_records));
  records.assign(buffer_.begin(), buffer_.begin() + n * header_.point_record_length);
  return n > 0;
}

bool LasReader::colorsAreSixteenBit() {
  if (sixteen_bit_colors_) return *sixteen_bit_colors_;
  const std::uint64_t resume = next_point_;
  next_point_ = 0;
  bool sixteen = false;
  const std::size_t length = header_.point_record_length;
  while (!sixteen) {
    const std::size_t n = readBlock(blockRecords());
    if (n == 0) break;
    for (std::size_t i = 0; i < n && !sixteen; ++i)
      for (int c = 0; c < 3; ++c)
        sixteen |= loadLe<std::uint16_t>(buffer_.data() + i * length + layout_.rgb + 2 * c) > 255;
  }
  next_point_ = resume;
  sixteen_bit_colors_ = sixteen;
  return sixteen;
}

bool LasReader::read(std::size_t max_points, PointChunk& chunk) { return readPoints(max_points, chunk, nullptr); }

bool LasReader::read(std::size_t max_points, PointChunk& chunk, std::vector<std::uint8_t>& classifications) {
  return readPoints(max_points, chunk, &classifications);
}

bool LasReader::readPoints(std::size_t max_points, PointChunk& chunk, std::vector<std::uint8_t>* classifications) {
  const std::size_t total = startChunk(max_points);
  const bool colors = hasColors();
  const bool sixteen_bit = colors && colorsAreSixteenBit();
  chunk.clear();
  chunk.resize(total, false, colors, false);
  if (classifications) classifications->resize(total);
  const std::size_t length = header_.point_record_length;
  for (std::size_t done = 0; done < total;) {
    const std::size_t n = readBlock(std::min(blockRecords(), total - done));
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint8_t* b = buffer_.data() + i * length;
      for (int a = 0; a < 3; ++a)
        chunk.positions[done + i][a] =
            loadLe<std::int32_t>(b + 4 * a) * header_.scale[a] + header_.offset[a];
      if (colors)
        for (int c = 0; c < 3; ++c)
          chunk.colors[done + i][c] =
              toEightBit(loadLe<std::uint16_t>(b + layout_.rgb + 2 * c), sixteen_bit);
      if (classifications) (*classifications)[done + i] = layout_.extended ? b[16] : (b[15] & 0x1F);
    }
    done += n;
  }
  return total > 0;
}

}  // namespace aerial_lift
