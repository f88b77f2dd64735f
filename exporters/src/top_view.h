#pragma once
// The labelled cloud seen from straight above, the viewer's base layer (a true orthophoto of the
// points): a raster over the ground plan whose cells take the colour of their highest point — the
// cloud's RGB, or a grey by height for a cloud without colour (LiDAR) — with cells that no point
// falls in filled from their neighbours once, and left transparent beyond that.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

class TopView {
 public:
  // Cells of about 1.5 points' spacing (the cloud's mean over its ground plan), at most
  // `max_pixels` across.
  TopView(const Eigen::AlignedBox3d& bounds, std::uint64_t points, int max_pixels = 2048);

  void add(const Eigen::Vector3d& position, const Rgb8* color);
  // RGBA, row 0 at the north edge (max y).
  cv::Mat4b image() const;

  Eigen::Vector2d min() const { return min_; }
  Eigen::Vector2d max() const { return min_ + cell_ * Eigen::Vector2d(columns_, rows_); }

 private:
  Eigen::Vector2d min_;
  double low_ = 0.0, high_ = 1.0;  // heights for the grey of colourless points
  double cell_ = 1.0;
  int columns_ = 1, rows_ = 1;
  std::vector<float> top_;  // height of the highest point per cell, -inf where none
  std::vector<Rgb8> color_;
};

}  // namespace aerial_lift
