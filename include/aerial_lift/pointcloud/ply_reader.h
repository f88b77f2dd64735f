#pragma once
// A streaming reader for the vertices of a PLY file (ascii, binary little- and big-endian), such as
// COLMAP's fused.ply (x y z nx ny nz red green blue) and the labelled clouds we write (class,
// building_id, confidence); a `classification` (PDAL) or `scalar_Classification` (CloudCompare)
// property is read into the classes as it is (LAS codes: see ingest/). Written by hand because PCL's reader loads the whole cloud into memory
// at once; this one yields chunks, so memory does not grow with the file.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "aerial_lift/pointcloud/point_source.h"

namespace aerial_lift {

enum class PlyScalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct PlyProperty {
  std::string name;
  PlyScalar type = PlyScalar::Float32;
  bool is_list = false;
  PlyScalar list_count_type = PlyScalar::UInt8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

class PlyReader : public PointSource {
 public:
  explicit PlyReader(const std::filesystem::path& path);
  ~PlyReader() override;

  std::uint64_t count() const override { return vertex_count_; }
  bool hasNormals() const override;
  bool hasColors() const override;
  bool hasProperty(const std::string& name) const;
  bool read(std::size_t max_points, PointChunk& chunk) override;

  const std::vector<std::string>& comments() const { return comments_; }
  const std::vector<PlyElement>& elements() const { return elements_; }

 private:
  enum class Format { Ascii, BinaryLittleEndian, BinaryBigEndian };
  void parseHeader();
  void decodeBinary(const unsigned char* record, std::size_t index, PointChunk& chunk) const;
  void decodeAscii(const std::string& line, std::size_t index, PointChunk& chunk);

  std::filesystem::path path_;
  std::ifstream stream_;
  Format format_ = Format::Ascii;
  std::vector<PlyElement> elements_;
  std::vector<std::string> comments_;
  std::uint64_t vertex_count_ = 0;
  std::uint64_t vertices_read_ = 0;
  std::size_t record_size_ = 0;
  std::uint64_t line_number_ = 0;
  // Where each property of the vertex lands in a chunk (see ply_reader.cc).
  struct Column;
  std::vector<Column> columns_;
  bool has_labels_ = false;  // a class or building_id property: chunks carry labels
  std::vector<unsigned char> buffer_;
};

}  // namespace aerial_lift
