#include "aerial_lift/analytics/building_heights.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aerial_lift/analytics/point_index.h"
#include "polygon_distance.h"

namespace aerial_lift {

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double t = rank - static_cast<double>(below);
  return values[below] + t * (values[above] - values[below]);
}

RoofHeights roofHeights(const std::vector<double>& point_z, const std::vector<double>& surface_z,
                        const HeightOptions& options) {
  RoofHeights heights;
  heights.p50 = percentile(point_z, 50.0);
  heights.p70 = percentile(point_z, 70.0);
  const std::vector<double>& ends = surface_z.empty() ? point_z : surface_z;
  heights.min = percentile(ends, options.roof_min_percentile);
  heights.max = percentile(ends, options.roof_max_percentile);
  // The ends come from the roof surface, the percentiles from the points: keep them ordered.
  heights.min = std::min(heights.min, heights.p50);
  heights.max = std::max(heights.max, heights.p70);
  return heights;
}

std::vector<std::size_t> consistentRoofPoints(const std::vector<Eigen::Vector3d>& points,
                                              const HeightOptions& options) {
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(points.size());
  for (const Eigen::Vector3d& p : points) xy.push_back(p.head<2>());
  const PointIndex2d index(xy);
  std::vector<std::size_t> kept;
  std::vector<std::size_t> neighbours;
  std::vector<double> distances, z;
  for (std::size_t i = 0; i < points.size(); ++i) {
    index.nearest(xy[i], options.outlier_neighbours + 1, neighbours, distances);
    z.clear();
    for (std::size_t n : neighbours)
      if (n != i) z.push_back(points[n].z());
    if (z.empty()) continue;
    auto middle = z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2);
    std::nth_element(z.begin(), middle, z.end());
    if (std::abs(points[i].z() - *middle) <= options.outlier_dz_m) kept.push_back(i);
  }
  return kept;
}

GroundPoints::GroundPoints(std::vector<Eigen::Vector3d> points, double cell_m)
    : points_(std::move(points)), cell_(cell_m) {
  if (points_.empty()) return;
  Eigen::Vector2d lo = points_.front().head<2>(), hi = lo;
  for (const Eigen::Vector3d& p : points_) lo = lo.cwiseMin(p.head<2>()), hi = hi.cwiseMax(p.head<2>());
  origin_ = lo;
  // Coarser cells where the points are few for their extent, so that the grid stays small.
  const double cells_allowed = 4.0 * static_cast<double>(points_.size()) + 1048576.0;
  while ((std::floor((hi.x() - lo.x()) / cell_) + 1) * (std::floor((hi.y() - lo.y()) / cell_) + 1) > cells_allowed)
    cell_ *= 2;
  width_ = static_cast<long>(std::floor((hi.x() - lo.x()) / cell_)) + 1;
  height_ = static_cast<long>(std::floor((hi.y() - lo.y()) / cell_)) + 1;
  std::vector<std::size_t> cell_of(points_.size());
  std::vector<std::size_t> counts(static_cast<std::size_t>(width_ * height_) + 1, 0);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const long cx = static_cast<long>((points_[i].x() - origin_.x()) / cell_);
    const long cy = static_cast<long>((points_[i].y() - origin_.y()) / cell_);
    cell_of[i] = static_cast<std::size_t>(cy * width_ + cx);
    ++counts[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < counts.size(); ++c) counts[c] += counts[c - 1];
  cell_start_ = counts;
  order_.resize(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) order_[counts[cell_of[i]]++] = i;
}

std::optional<double> GroundPoints::heightAround(const MultiPolygon& footprint, double buffer,
                                                 double p) const {
  if (points_.empty() || footprint.empty()) return std::nullopt;
  const Bounds2d bounds = boundsOf(footprint);
  const auto clampX = [&](double x) { return std::clamp(static_cast<long>(std::floor((x - origin_.x()) / cell_)), 0L, width_ - 1); };
  const auto clampY = [&](double y) { return std::clamp(static_cast<long>(std::floor((y - origin_.y()) / cell_)), 0L, height_ - 1); };
  const long x0 = clampX(bounds.min.x() - buffer), x1 = clampX(bounds.max.x() + buffer);
  const long y0 = clampY(bounds.min.y() - buffer), y1 = clampY(bounds.max.y() + buffer);
  std::vector<double> z;
  for (long cy = y0; cy <= y1; ++cy)
    for (long cx = x0; cx <= x1; ++cx) {
      const auto c = static_cast<std::size_t>(cy * width_ + cx);
      for (std::size_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const Eigen::Vector3d& point = points_[order_[k]];
        const Eigen::Vector2d xy = point.head<2>();
        if ((xy.array() < bounds.min.array() - buffer).any() || (xy.array() > bounds.max.array() + buffer).any())
          continue;
        if (contains(footprint, xy) || distanceToBoundary(xy, footprint) > buffer) continue;
        z.push_back(point.z());
      }
    }
  if (z.empty()) return std::nullopt;
  return percentile(std::move(z), p);
}

}  // namespace aerial_lift
