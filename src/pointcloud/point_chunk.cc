#include "aerial_lift/pointcloud/point_chunk.h"

#include "aerial_lift/pointcloud/point_source.h"

#include <type_traits>

namespace aerial_lift {

void PointChunk::clear() {
  positions.clear();
  normals.clear();
  colors.clear();
  classes.clear();
  building_ids.clear();
  confidences.clear();
}

void PointChunk::resize(std::size_t count, bool with_normals, bool with_colors, bool with_labels) {
  positions.resize(count);
  normals.resize(with_normals ? count : 0);
  colors.resize(with_colors ? count : 0);
  classes.resize(with_labels ? count : 0);
  building_ids.resize(with_labels ? count : 0);
  confidences.resize(with_labels ? count : 0);
}

namespace {
template <typename T>
void appendTo(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}
}  // namespace

void PointChunk::append(const PointChunk& other) {
  appendTo(positions, other.positions);
  appendTo(normals, other.normals);
  appendTo(colors, other.colors);
  appendTo(classes, other.classes);
  appendTo(building_ids, other.building_ids);
  appendTo(confidences, other.confidences);
}

PointChunk PointChunk::slice(std::size_t begin, std::size_t end) const {
  const auto part = [&](const auto& values) {
    using Values = std::decay_t<decltype(values)>;
    return values.empty() ? Values() : Values(values.begin() + begin, values.begin() + end);
  };
  PointChunk chunk;
  chunk.positions = part(positions);
  chunk.normals = part(normals);
  chunk.colors = part(colors);
  chunk.classes = part(classes);
  chunk.building_ids = part(building_ids);
  chunk.confidences = part(confidences);
  return chunk;
}

PointChunk readAllPoints(PointSource& source, std::size_t piece) {
  PointChunk all, chunk;
  while (source.read(piece, chunk)) all.append(chunk);
  return all;
}

}  // namespace aerial_lift
