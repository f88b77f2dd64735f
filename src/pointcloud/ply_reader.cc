#include "aerial_lift/pointcloud/ply_reader.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <sstream>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

enum class Target { Skip, X, Y, Z, NX, NY, NZ, Red, Green, Blue, Class, BuildingId, Confidence };

bool parseScalar(const std::string& name, PlyScalar& type) {
  static const std::pair<const char*, PlyScalar> kNames[] = {
      {"char", PlyScalar::Int8},     {"int8", PlyScalar::Int8},       {"uchar", PlyScalar::UInt8},
      {"uint8", PlyScalar::UInt8},   {"short", PlyScalar::Int16},     {"int16", PlyScalar::Int16},
      {"ushort", PlyScalar::UInt16}, {"uint16", PlyScalar::UInt16},   {"int", PlyScalar::Int32},
      {"int32", PlyScalar::Int32},   {"uint", PlyScalar::UInt32},     {"uint32", PlyScalar::UInt32},
      {"float", PlyScalar::Float32}, {"float32", PlyScalar::Float32}, {"double", PlyScalar::Float64},
      {"float64", PlyScalar::Float64}};
  for (const auto& [n, t] : kNames)
    if (name == n) {
      type = t;
      return true;
    }
  return false;
}

std::size_t scalarSize(PlyScalar type) {
  switch (type) {
    case PlyScalar::Int8:
    case PlyScalar::UInt8:
      return 1;
    case PlyScalar::Int16:
    case PlyScalar::UInt16:
      return 2;
    case PlyScalar::Int32:
    case PlyScalar::UInt32:
    case PlyScalar::Float32:
      return 4;
    case PlyScalar::Float64:
      return 8;
  }
  return 0;
}

Target targetOf(const std::string& name) {
  static const std::pair<const char*, Target> kTargets[] = {
      {"x", Target::X},           {"y", Target::Y},
      {"z", Target::Z},           {"nx", Target::NX},
      {"ny", Target::NY},         {"nz", Target::NZ},
      {"red", Target::Red},       {"green", Target::Green},
      {"blue", Target::Blue},     {"diffuse_red", Target::Red},
      {"diffuse_green", Target::Green}, {"diffuse_blue", Target::Blue},
      {"class", Target::Class},   {"building_id", Target::BuildingId},
      {"classification", Target::Class}, {"scalar_Classification", Target::Class},
      {"confidence", Target::Confidence}};
  for (const auto& [n, t] : kTargets)
    if (name == n) return t;
  return Target::Skip;
}

template <typename T>
T loadSwapped(const unsigned char* p, bool swap) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (swap) std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

double loadScalar(const unsigned char* p, PlyScalar type, bool swap) {
  switch (type) {
    case PlyScalar::Int8:
      return loadSwapped<std::int8_t>(p, swap);
    case PlyScalar::UInt8:
      return loadSwapped<std::uint8_t>(p, swap);
    case PlyScalar::Int16:
      return loadSwapped<std::int16_t>(p, swap);
    case PlyScalar::UInt16:
      return loadSwapped<std::uint16_t>(p, swap);
    case PlyScalar::Int32:
      return loadSwapped<std::int32_t>(p, swap);
    case PlyScalar::UInt32:
      return loadSwapped<std::uint32_t>(p, swap);
    case PlyScalar::Float32:
      return loadSwapped<float>(p, swap);
    case PlyScalar::Float64:
      return loadSwapped<double>(p, swap);
  }
  return 0;
}

// A stored value as an unsigned integer: below 0 (and NaN) is 0, above the type's range its largest.
template <typename T>
T clampedTo(double v) {
  constexpr double kMax = static_cast<double>(std::numeric_limits<T>::max());
  return !(v > 0.0) ? T{0} : v >= kMax ? std::numeric_limits<T>::max() : static_cast<T>(v);
}
std::uint8_t toByte(double v) { return clampedTo<std::uint8_t>(v); }

void store(Target target, double value, std::size_t i, PointChunk& chunk) {
  switch (target) {
    case Target::X: chunk.positions[i].x() = value; break;
    case Target::Y: chunk.positions[i].y() = value; break;
    case Target::Z: chunk.positions[i].z() = value; break;
    case Target::NX: chunk.normals[i].x() = static_cast<float>(value); break;
    case Target::NY: chunk.normals[i].y() = static_cast<float>(value); break;
    case Target::NZ: chunk.normals[i].z() = static_cast<float>(value); break;
    case Target::Red: chunk.colors[i][0] = toByte(value); break;
    case Target::Green: chunk.colors[i][1] = toByte(value); break;
    case Target::Blue: chunk.colors[i][2] = toByte(value); break;
    case Target::Class: chunk.classes[i] = toByte(value); break;
    case Target::BuildingId: chunk.building_ids[i] = clampedTo<std::uint32_t>(value); break;
    case Target::Confidence: chunk.confidences[i] = toByte(value); break;
    case Target::Skip: break;
  }
}

}  // namespace

struct PlyReader::Column {
  Target target = Target::Skip;
  PlyScalar type = PlyScalar::Float32;
  std::size_t offset = 0;  // byte offset inside a binary record
};

PlyReader::PlyReader(const std::filesystem::path& path) : path_(path) {
  requireReadableFile(path_);
  stream_.open(path_, std::ios::binary);
  if (!stream_) throw fileError(path_, "cannot be opened for reading");
  parseHeader();
}

PlyReader::~PlyReader() = default;

void PlyReader::parseHeader() {
  std::string line;
  auto next = [&]() {
    if (!std::getline(stream_, line) || line.size() > 4096)
      throw fileError(path_, "not a PLY file (header not terminated by end_header)");
    ++line_number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
  };
  next();
  if (line != "ply") throw fileError(path_, "not a PLY file (missing \"ply\" magic)");
  bool have_format = false;
  for (;;) {
    next();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") break;
    if (keyword.empty() || keyword == "obj_info") continue;
    if (keyword == "comment") {
      comments_.push_back(line.size() > 8 ? line.substr(8) : "");
    } else if (keyword == "format") {
      std::string format, version;
      words >> format >> version;
      if (format == "ascii") format_ = Format::Ascii;
      else if (format == "binary_little_endian") format_ = Format::BinaryLittleEndian;
      else if (format == "binary_big_endian") format_ = Format::BinaryBigEndian;
      else throw fileError(path_, "unknown PLY format \"" + format + "\"");
      have_format = true;
    } else if (keyword == "element") {
      PlyElement element;
      if (!(words >> element.name >> element.count))
        throw fileError(path_, "header line " + std::to_string(line_number_) + ": bad element line");
      elements_.push_back(element);
    } else if (keyword == "property") {
      if (elements_.empty())
        throw fileError(path_, "header line " + std::to_string(line_number_) + ": property before any element");
      PlyProperty property;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        property.is_list = true;
        if (!parseScalar(count_type, property.list_count_type) || !parseScalar(item_type, property.type))
          throw fileError(path_, "header line " + std::to_string(line_number_) + ": unknown list type");
      } else if (!parseScalar(type, property.type)) {
        throw fileError(path_, "header line " + std::to_string(line_number_) + ": unknown property type \"" + type + "\"");
      }
      if (!(words >> property.name))
        throw fileError(path_, "header line " + std::to_string(line_number_) + ": property without a name");
      elements_.back().properties.push_back(property);
    } else {
      throw fileError(path_, "header line " + std::to_string(line_number_) + ": unknown keyword \"" + keyword + "\"");
    }
  }
  if (!have_format) throw fileError(path_, "PLY header has no format line");
  if (elements_.empty() || elements_.front().name != "vertex")
    throw fileError(path_, "PLY file must start with a vertex element");
  const PlyElement& vertex = elements_.front();
  vertex_count_ = vertex.count;
  std::size_t offset = 0;
  bool has[3] = {false, false, false};
  for (const auto& property : vertex.properties) {
    if (property.is_list) throw fileError(path_, "list properties on vertices are not supported");
    Column column;
    column.target = targetOf(property.name);
    column.type = property.type;
    column.offset = offset;
    offset += scalarSize(property.type);
    if (column.target == Target::X) has[0] = true;
    if (column.target == Target::Y) has[1] = true;
    if (column.target == Target::Z) has[2] = true;
    columns_.push_back(column);
  }
  if (!has[0] || !has[1] || !has[2]) throw fileError(path_, "vertices lack x, y or z");
  record_size_ = offset;
  // A colour or normal needs all three of its properties and a confidence a label beside it: a
  // property whose group the chunks do not carry is skipped.
  for (const Column& c : columns_) has_labels_ |= c.target == Target::Class || c.target == Target::BuildingId;
  const bool colors = hasColors(), normals = hasNormals();
  for (Column& c : columns_) {
    const bool colour = c.target == Target::Red || c.target == Target::Green || c.target == Target::Blue;
    const bool normal = c.target == Target::NX || c.target == Target::NY || c.target == Target::NZ;
    if ((colour && !colors) || (normal && !normals) || (c.target == Target::Confidence && !has_labels_)) c.target = Target::Skip;
  }
  if (format_ != Format::Ascii) {
    std::error_code ec;
    const auto file_size = std::filesystem::file_size(path_, ec);
    const auto data = static_cast<std::uint64_t>(stream_.tellg());
    if (record_size_ == 0 || vertex_count_ > (file_size - data) / record_size_)
      throw fileError(path_, "truncated: header announces " + std::to_string(vertex_count_) +
                                 " vertices of " + std::to_string(record_size_) + " bytes but only " +
                                 std::to_string(file_size - data) + " bytes follow");
  }
}

bool PlyReader::hasProperty(const std::string& name) const {
  for (const auto& p : elements_.front().properties)
    if (p.name == name) return true;
  return false;
}

bool PlyReader::hasNormals() const { return hasProperty("nx") && hasProperty("ny") && hasProperty("nz"); }
bool PlyReader::hasColors() const {
  return (hasProperty("red") && hasProperty("green") && hasProperty("blue")) ||
         (hasProperty("diffuse_red") && hasProperty("diffuse_green") && hasProperty("diffuse_blue"));
}

void PlyReader::decodeBinary(const unsigned char* record, std::size_t index, PointChunk& chunk) const {
  const bool swap = format_ == Format::BinaryBigEndian;
  for (const Column& c : columns_)
    if (c.target != Target::Skip) store(c.target, loadScalar(record + c.offset, c.type, swap), index, chunk);
}

void PlyReader::decodeAscii(const std::string& line, std::size_t index, PointChunk& chunk) {
  const char* p = line.c_str();
  for (const Column& c : columns_) {
    char* end = nullptr;
    const double value = std::strtod(p, &end);
    if (end == p)
      throw fileError(path_, "vertex " + std::to_string(vertices_read_ + index) +
                                 ": expected " + std::to_string(columns_.size()) + " numbers");
    p = end;
    store(c.target, value, index, chunk);
  }
}

bool PlyReader::read(std::size_t max_points, PointChunk& chunk) {
  const std::uint64_t left = vertex_count_ - vertices_read_;
  const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(left, max_points));
  chunk.clear();
  chunk.resize(n, hasNormals(), hasColors(), has_labels_);
  if (n == 0) return false;
  if (format_ == Format::Ascii) {
    std::string line;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::getline(stream_, line))
        throw fileError(path_, "truncated: " + std::to_string(vertex_count_) +
                                   " vertices announced, " + std::to_string(vertices_read_ + i) + " found");
      decodeAscii(line, i, chunk);
    }
  } else {
    buffer_.resize(n * record_size_);
    stream_.read(reinterpret_cast<char*>(buffer_.data()), static_cast<std::streamsize>(buffer_.size()));
    if (static_cast<std::size_t>(stream_.gcount()) != buffer_.size())
      throw fileError(path_, "truncated while reading vertex " + std::to_string(vertices_read_));
    for (std::size_t i = 0; i < n; ++i) decodeBinary(buffer_.data() + i * record_size_, i, chunk);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!chunk.positions[i].allFinite())
      throw fileError(path_, "vertex " + std::to_string(vertices_read_ + i) + " has a non-finite position");
  vertices_read_ += n;
  return true;
}

}  // namespace aerial_lift
