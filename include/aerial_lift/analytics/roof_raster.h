#pragma once
// A building's roof on a square raster over its footprint: per cell inside the footprint the roof
// height and the roof plane it lies on (gaps in the points filled from the nearest roof points),
// and from it the 3DBAG-style volume (roof height above ground integrated over the footprint) and
// the 3-D roof area.

#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/analytics/roof_planes.h"
#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

struct RoofRasterOptions {
  double cell_m = 0.5;
  // A cell's height is the median z of its `neighbours` nearest roof points (in XY), or the height
  // of the plane of the nearest plane inlier when that plane lies within plane_tolerance_m of it.
  std::size_t neighbours = 5;
  double plane_tolerance_m = 0.6;
};

struct RoofRaster {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // lower-left corner of cell (0, 0)
  double cell = 0.5;
  int width = 0, height = 0;
  std::vector<float> z;    // roof height of each cell, NaN outside the footprint
  std::vector<int> plane;  // index of the cell's roof plane, -1 for none or outside
  double footprint_area = 0.0;

  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i); }
  bool inside(std::size_t k) const { return !std::isnan(z[k]); }
  Eigen::Vector2d centre(int i, int j) const { return origin + cell * Eigen::Vector2d(i + 0.5, j + 0.5); }
  std::size_t insideCount() const;
};

// `roof_points` must not be empty.
RoofRaster rasteriseRoof(const MultiPolygon& footprint, const std::vector<Eigen::Vector3d>& roof_points,
                         const std::vector<DetectedPlane>& planes, const RoofRasterOptions& options = {});

// Integral of max(0, roof z - ground_z) over the footprint, m³ (the mean over the cells times the
// exact footprint area, so that the cells cut by the outline do not bias it).
double rasterVolume(const RoofRaster& raster, double ground_z);

struct RoofAreas {
  double total = 0.0;              // m², along the slopes
  std::vector<double> per_plane;   // m², one per plane
};
// Each cell counts its area divided by the cosine of its plane's slope (cells without a plane
// count flat), scaled to the exact footprint area.
RoofAreas rasterRoofAreas(const RoofRaster& raster, const std::vector<DetectedPlane>& planes);

}  // namespace aerial_lift
