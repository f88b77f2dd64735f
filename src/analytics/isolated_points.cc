#include "aerial_lift/analytics/isolated_points.h"

#include "aerial_lift/analytics/point_index.h"

namespace aerial_lift {

std::vector<std::size_t> supportedPoints(const std::vector<Eigen::Vector3d>& points, double radius,
                                         std::size_t neighbours) {
  const PointIndex3d index(points);
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (index.countWithin(points[i], radius) > neighbours) kept.push_back(i);  // the point counts itself
  return kept;
}

}  // namespace aerial_lift
