#pragma once
// The 3DBAG-style heights of a building: percentiles of its roof points (robust to MVS outliers)
// and the ground height around its footprint (b3_h_maaiveld: a low percentile of the ground
// points in a buffer outside the footprint).

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

struct HeightOptions {
  // Ground: ground_percentile of the ground-class points outside the footprint and at most
  // ground_buffer_m from it.
  double ground_buffer_m = 4.0;
  double ground_percentile = 5.0;
  // Roof outliers: a roof point is dropped when its z differs by more than outlier_dz_m from the
  // median z of its outlier_neighbours nearest roof points (in XY). Rooftop structures and ridges
  // pass, isolated MVS outliers above or below the roof do not.
  std::size_t outlier_neighbours = 8;
  double outlier_dz_m = 1.0;
  // roof_z_min and roof_z_max are these percentiles of the roof surface (the roof raster's cell
  // heights: local medians of the roof points, or the fitted plane), not of the points: the
  // extreme percentiles of noisy points sit about 2.6 σ of the MVS noise beyond the surface, the
  // local medians do not, and the few outliers the local test lets through are outvoted.
  double roof_min_percentile = 0.5;
  double roof_max_percentile = 99.5;
};

// The p-th percentile (0..100) with linear interpolation between order statistics; NaN when
// `values` is empty.
double percentile(std::vector<double> values, double p);

struct RoofHeights {
  double min = 0.0, p50 = 0.0, p70 = 0.0, max = 0.0;
};

// p50 and p70 from the z of the (outlier-free) roof points, as 3DBAG; min and max the robust-end
// percentiles of `surface_z` (the roof raster's heights), or of the points when it is empty; the
// ends are widened to p50 / p70 where the two sets disagree, so min <= p50 <= p70 <= max.
// `point_z` must not be empty.
RoofHeights roofHeights(const std::vector<double>& point_z, const std::vector<double>& surface_z,
                        const HeightOptions& options = {});

// Indices of the roof points that pass the local median test of HeightOptions.
std::vector<std::size_t> consistentRoofPoints(const std::vector<Eigen::Vector3d>& points,
                                              const HeightOptions& options = {});

// The ground points of the whole cloud on a uniform XY grid, queried per footprint.
class GroundPoints {
 public:
  explicit GroundPoints(std::vector<Eigen::Vector3d> points, double cell_m = 4.0);

  std::size_t size() const { return points_.size(); }
  // The percentile of the z of the ground points outside the footprint within `buffer` metres of
  // it; nullopt when there are none.
  std::optional<double> heightAround(const MultiPolygon& footprint, double buffer, double percentile) const;

 private:
  std::vector<Eigen::Vector3d> points_;
  double cell_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  long width_ = 0, height_ = 0;
  std::vector<std::size_t> cell_start_;  // CSR layout: points of cell c are order_[start[c], start[c+1])
  std::vector<std::size_t> order_;
};

}  // namespace aerial_lift
