#pragma once
// The reader side of the point pipeline: a stage that yields a cloud chunk by chunk.

#include <cstddef>
#include <cstdint>
#include <string>

#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

class PointSource {
 public:
  virtual ~PointSource() = default;
  // Number of points the source announces (header count).
  virtual std::uint64_t count() const = 0;
  // Which optional attributes the points carry.
  virtual bool hasNormals() const = 0;
  virtual bool hasColors() const = 0;
  // Replaces `chunk` with up to `max_points` next points; false once the source is exhausted.
  virtual bool read(std::size_t max_points, PointChunk& chunk) = 0;
};

}  // namespace aerial_lift
