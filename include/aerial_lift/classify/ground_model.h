#pragma once
// A digital terrain model of a point cloud, what the point classifier measures height above
// ground from: the lowest point of each cell of a ground-plan grid, PCL's approximate progressive
// morphological filter (Zhang et al. 2003) to tell the ground cells from those under roofs and
// crowns, and the cells without ground filled in from the ground around them (OpenCV's inpainting).

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace aerial_lift {

struct GroundModelOptions {
  double cell_m = 1.0;
  double max_window_m = 48.0;       // the filter's largest opening: wider than the widest building
  double slope = 0.3;               // terrain slope the filter tolerates (rise per run)
  double initial_distance_m = 0.3;  // height above the opened surface still ground, smallest window
  double max_distance_m = 3.0;      // ... and at most, for the largest windows
};

class GroundModel {
 public:
  // Error for no points.
  GroundModel(const std::vector<Eigen::Vector3d>& positions, const GroundModelOptions& options);

  // Ground height under (x, y); beyond the grid, the nearest edge cell's.
  double groundZ(double x, double y) const;
  double heightAbove(const Eigen::Vector3d& p) const { return p.z() - groundZ(p.x(), p.y()); }
  // Cells the filter kept as ground, of all cells holding points.
  double groundCellShare() const { return ground_cell_share_; }

 private:
  Eigen::Vector2d origin_;
  double cell_m_;
  cv::Mat1f ground_z_;  // rows = y cells, cols = x cells
  double ground_cell_share_ = 0.0;
};

}  // namespace aerial_lift
