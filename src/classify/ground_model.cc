#include "aerial_lift/classify/ground_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/photo.hpp>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/approximate_progressive_morphological_filter.h>
// The filter's template compiled here, with this project's flags: the instance in PCL's library is
// built for another Eigen alignment (-march=native here), and its object layout would not match.
#include <pcl/segmentation/impl/approximate_progressive_morphological_filter.hpp>

#include "aerial_lift/core/error.h"

namespace aerial_lift {

GroundModel::GroundModel(const std::vector<Eigen::Vector3d>& positions, const GroundModelOptions& options)
    : cell_m_(options.cell_m) {
  if (positions.empty()) throw Error("ground model: no points");
  if (!(options.cell_m > 0.0)) throw Error("ground model: the cell size must be positive");
  Eigen::Vector2d lo = positions.front().head<2>(), hi = lo;
  for (const Eigen::Vector3d& p : positions) {
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  }
  origin_ = lo;
  const int cols = static_cast<int>(std::floor((hi.x() - lo.x()) / cell_m_)) + 1;
  const int rows = static_cast<int>(std::floor((hi.y() - lo.y()) / cell_m_)) + 1;
  cv::Mat1f lowest(rows, cols, std::numeric_limits<float>::infinity());
  for (const Eigen::Vector3d& p : positions) {
    float& z = lowest(static_cast<int>((p.y() - lo.y()) / cell_m_), static_cast<int>((p.x() - lo.x()) / cell_m_));
    z = std::min(z, static_cast<float>(p.z()));
  }

  // The filter on the cells' lowest points, at the cells' centres.
  pcl::PointCloud<pcl::PointXYZ>::Ptr cells(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<cv::Point> cell_of;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      if (std::isfinite(lowest(r, c))) {
        cells->push_back(pcl::PointXYZ(static_cast<float>((c + 0.5) * cell_m_), static_cast<float>((r + 0.5) * cell_m_), lowest(r, c)));
        cell_of.emplace_back(c, r);
      }
  pcl::ApproximateProgressiveMorphologicalFilter<pcl::PointXYZ> filter;
  filter.setInputCloud(cells);
  filter.setCellSize(static_cast<float>(cell_m_));
  filter.setMaxWindowSize(std::max(3, static_cast<int>(std::lround(options.max_window_m / cell_m_))));
  filter.setSlope(static_cast<float>(options.slope));
  filter.setInitialDistance(static_cast<float>(options.initial_distance_m));
  filter.setMaxDistance(static_cast<float>(options.max_distance_m));
  pcl::Indices ground;
  filter.extract(ground);
  ground_cell_share_ = cell_of.empty() ? 0.0 : static_cast<double>(ground.size()) / cell_of.size();

  // Ground cells keep their lowest point's height; the others are filled in below.
  cv::Mat1b not_ground(rows, cols, std::uint8_t{1});
  ground_z_ = cv::Mat1f(rows, cols, 0.0f);
  for (const int i : ground) {
    not_ground(cell_of[i]) = 0;
    ground_z_(cell_of[i]) = lowest(cell_of[i]);
  }
  if (ground.empty()) {  // nothing looked like ground: the lowest point of the cloud
    float z = std::numeric_limits<float>::infinity();
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) z = std::min(z, lowest(r, c));
    ground_z_.setTo(z);
    return;
  }
  // Navier-Stokes inpainting carries the ground's slope from a hole's border into it, so that the
  // terrain under a roof follows the ground around it (on the toy city's 3 % slope, 95 % of roof
  // points within 0.15 m; Telea's method 1.6 m, the nearest ground cell's height 0.6 m).
  cv::Mat1f filled;
  cv::inpaint(ground_z_, not_ground, filled, 3.0, cv::INPAINT_NS);
  ground_z_ = filled;
}

double GroundModel::groundZ(double x, double y) const {
  const int c = std::clamp(static_cast<int>(std::floor((x - origin_.x()) / cell_m_)), 0, ground_z_.cols - 1);
  const int r = std::clamp(static_cast<int>(std::floor((y - origin_.y()) / cell_m_)), 0, ground_z_.rows - 1);
  return ground_z_(r, c);
}

}  // namespace aerial_lift
