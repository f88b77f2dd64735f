#pragma once
// A filter stage of the point pipeline: the points of a source that lie in an axis-aligned box (a
// block's box), with their positions in the source, so that what is computed for them can be put
// back in the whole cloud's order.

#include <Eigen/Geometry>
#include <vector>

#include "aerial_lift/pointcloud/point_source.h"

namespace aerial_lift {

class BoxFilter : public PointSource {
 public:
  BoxFilter(PointSource& source, const Eigen::AlignedBox3d& box) : source_(source), box_(box) {}
  // The source's count: at most this many points pass.
  std::uint64_t count() const override { return source_.count(); }
  bool hasNormals() const override { return source_.hasNormals(); }
  bool hasColors() const override { return source_.hasColors(); }
  bool read(std::size_t max_points, PointChunk& chunk) override;
  // The source positions of every point passed so far, ascending.
  const std::vector<std::uint64_t>& indices() const { return indices_; }

 private:
  PointSource& source_;
  Eigen::AlignedBox3d box_;
  std::vector<std::uint64_t> indices_;
  std::uint64_t next_index_ = 0;  // the source position of the next point read
  PointChunk input_;
};

}  // namespace aerial_lift
