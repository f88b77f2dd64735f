#include "aerial_lift/pointcloud/memory_point_source.h"

#include <algorithm>

namespace aerial_lift {

MemoryPointSource::MemoryPointSource(PointChunk points)
    : points_(std::move(points)), announced_(points_.size()) {}

MemoryPointSource::MemoryPointSource(PointChunk points, std::uint64_t announced)
    : points_(std::move(points)), announced_(announced) {}

bool MemoryPointSource::read(std::size_t max_points, PointChunk& chunk) {
  chunk.clear();
  if (next_ >= points_.size()) return false;
  const std::size_t end = std::min(points_.size(), next_ + max_points);
  chunk = points_.slice(next_, end);
  next_ = end;
  return true;
}

}  // namespace aerial_lift
