#include "aerial_lift/analytics/roof_raster.h"

#include <algorithm>
#include <limits>

#include "aerial_lift/analytics/point_index.h"
#include "polygon_distance.h"

namespace aerial_lift {

namespace {

// Cells at most this many per raster: a larger footprint gets coarser cells.
constexpr double kMaxCells = 4.0e6;

}  // namespace

std::size_t RoofRaster::insideCount() const {
  return static_cast<std::size_t>(std::count_if(z.begin(), z.end(), [](float v) { return !std::isnan(v); }));
}

RoofRaster rasteriseRoof(const MultiPolygon& footprint, const std::vector<Eigen::Vector3d>& roof_points,
                         const std::vector<DetectedPlane>& planes, const RoofRasterOptions& options) {
  RoofRaster raster;
  raster.footprint_area = area(footprint);
  const Bounds2d bounds = boundsOf(footprint);
  const Eigen::Vector2d extent = bounds.max - bounds.min;
  raster.cell = std::max(options.cell_m, std::sqrt(extent.x() * extent.y() / kMaxCells));
  raster.origin = bounds.min;
  raster.width = static_cast<int>(std::ceil(extent.x() / raster.cell)) + 1;
  raster.height = static_cast<int>(std::ceil(extent.y() / raster.cell)) + 1;
  const std::size_t cells = static_cast<std::size_t>(raster.width) * static_cast<std::size_t>(raster.height);
  raster.z.assign(cells, std::numeric_limits<float>::quiet_NaN());
  raster.plane.assign(cells, -1);

  std::vector<Eigen::Vector2d> xy;
  for (const Eigen::Vector3d& p : roof_points) xy.push_back(p.head<2>());
  const PointIndex2d roof_index(xy);
  std::vector<Eigen::Vector2d> inlier_xy;
  std::vector<int> inlier_plane;
  for (std::size_t k = 0; k < planes.size(); ++k)
    for (std::size_t i : planes[k].inliers) {
      inlier_xy.push_back(xy[i]);
      inlier_plane.push_back(static_cast<int>(k));
    }
  const PointIndex2d inlier_index(inlier_xy);

  std::vector<std::size_t> neighbours;
  std::vector<double> distances, z;
  for (int j = 0; j < raster.height; ++j)
    for (int i = 0; i < raster.width; ++i) {
      const Eigen::Vector2d centre = raster.centre(i, j);
      if (!contains(footprint, centre)) continue;
      roof_index.nearest(centre, options.neighbours, neighbours, distances);
      z.clear();
      for (std::size_t n : neighbours) z.push_back(roof_points[n].z());
      auto middle = z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2);
      std::nth_element(z.begin(), middle, z.end());
      double height = *middle;
      int plane = -1;
      if (inlier_index.size() > 0) {
        const int candidate = inlier_plane[inlier_index.nearest(centre, 1).front()];
        const double plane_z = planeZ(planes[static_cast<std::size_t>(candidate)].plane, centre);
        if (std::abs(plane_z - height) <= options.plane_tolerance_m) height = plane_z, plane = candidate;
      }
      raster.z[raster.index(i, j)] = static_cast<float>(height);
      raster.plane[raster.index(i, j)] = plane;
    }
  return raster;
}

double rasterVolume(const RoofRaster& raster, double ground_z) {
  double sum = 0.0;
  std::size_t count = 0;
  for (float z : raster.z)
    if (!std::isnan(z)) sum += std::max(0.0, static_cast<double>(z) - ground_z), ++count;
  return count > 0 ? raster.footprint_area * sum / static_cast<double>(count) : 0.0;
}

RoofAreas rasterRoofAreas(const RoofRaster& raster, const std::vector<DetectedPlane>& planes) {
  RoofAreas areas;
  areas.per_plane.assign(planes.size(), 0.0);
  std::vector<double> stretch(planes.size());
  for (std::size_t k = 0; k < planes.size(); ++k) stretch[k] = 1.0 / std::abs(planes[k].plane[2]);
  const std::size_t inside = raster.insideCount();
  if (inside == 0) return areas;
  const double cell_area = raster.footprint_area / static_cast<double>(inside);
  for (std::size_t c = 0; c < raster.z.size(); ++c) {
    if (!raster.inside(c)) continue;
    const int plane = raster.plane[c];
    const double a = cell_area * (plane >= 0 ? stretch[static_cast<std::size_t>(plane)] : 1.0);
    areas.total += a;
    if (plane >= 0) areas.per_plane[static_cast<std::size_t>(plane)] += a;
  }
  return areas;
}

}  // namespace aerial_lift
