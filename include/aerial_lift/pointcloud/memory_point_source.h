#pragma once
// A cloud held in memory as a source of the point pipeline: its points in pieces of the requested
// size, so that what streams files can take a cloud already read (a joined survey, a test's points).

#include <cstdint>

#include "aerial_lift/pointcloud/point_source.h"

namespace aerial_lift {

class MemoryPointSource : public PointSource {
 public:
  explicit MemoryPointSource(PointChunk points);
  // Announces `announced` points, as a file header may announce more than the file holds.
  MemoryPointSource(PointChunk points, std::uint64_t announced);
  std::uint64_t count() const override { return announced_; }
  bool hasNormals() const override { return !points_.normals.empty(); }
  bool hasColors() const override { return !points_.colors.empty(); }
  bool read(std::size_t max_points, PointChunk& chunk) override;

 private:
  PointChunk points_;
  std::uint64_t announced_ = 0;
  std::size_t next_ = 0;
};

}  // namespace aerial_lift
