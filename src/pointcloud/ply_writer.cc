#include "aerial_lift/pointcloud/ply_writer.h"

#include <cstring>

#include "aerial_lift/core/error.h"

namespace aerial_lift {

PlyPointWriter::PlyPointWriter(const std::filesystem::path& path, const PlyLayout& layout,
                               std::uint64_t count, const std::vector<std::string>& comments)
    : file_(std::make_unique<AtomicFile>(path)), layout_(layout), expected_(count) {
  auto& out = file_->stream();
  out << "ply\nformat binary_little_endian 1.0\n";
  for (const auto& c : comments) out << "comment " << c << "\n";
  out << "element vertex " << count << "\n";
  const char* type = layout.double_positions ? "double" : "float";
  for (const char* axis : {"x", "y", "z"}) out << "property " << type << " " << axis << "\n";
  if (layout.normals)
    for (const char* n : {"nx", "ny", "nz"}) out << "property float " << n << "\n";
  if (layout.colors)
    for (const char* c : {"red", "green", "blue"}) out << "property uchar " << c << "\n";
  if (layout.classes) out << "property uchar class\n";
  if (layout.building_ids) out << "property uint building_id\n";
  if (layout.confidences) out << "property uchar confidence\n";
  out << "end_header\n";
}

void PlyPointWriter::write(const PointChunk& chunk) {
  const std::size_t n = chunk.size();
  auto require = [&](bool needed, std::size_t size, const char* what) {
    if (needed && size != n)
      throw fileError(file_->destination(), std::string("internal: chunk lacks ") + what);
  };
  require(layout_.normals, chunk.normals.size(), "normals");
  require(layout_.colors, chunk.colors.size(), "colours");
  require(layout_.classes, chunk.classes.size(), "classes");
  require(layout_.building_ids, chunk.building_ids.size(), "building ids");
  require(layout_.confidences, chunk.confidences.size(), "confidences");
  const std::size_t record = (layout_.double_positions ? 24 : 12) + (layout_.normals ? 12 : 0) +
                             (layout_.colors ? 3 : 0) + (layout_.classes ? 1 : 0) +
                             (layout_.building_ids ? 4 : 0) + (layout_.confidences ? 1 : 0);
  buffer_.resize(record * n);
  char* p = buffer_.data();
  auto put = [&p](const auto& value) {
    std::memcpy(p, &value, sizeof value);
    p += sizeof value;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& x = chunk.positions[i];
    if (layout_.double_positions) {
      put(x.x()), put(x.y()), put(x.z());
    } else {
      put(float(x.x())), put(float(x.y())), put(float(x.z()));
    }
    if (layout_.normals) put(chunk.normals[i].x()), put(chunk.normals[i].y()), put(chunk.normals[i].z());
    if (layout_.colors) put(chunk.colors[i]);
    if (layout_.classes) put(chunk.classes[i]);
    if (layout_.building_ids) put(chunk.building_ids[i]);
    if (layout_.confidences) put(chunk.confidences[i]);
  }
  file_->stream().write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  written_ += n;
}

void PlyPointWriter::commit() {
  if (written_ != expected_)
    throw fileError(file_->destination(), "internal: " + std::to_string(written_) +
                                               " points written, header says " +
                                               std::to_string(expected_));
  file_->commit();
}

}  // namespace aerial_lift
