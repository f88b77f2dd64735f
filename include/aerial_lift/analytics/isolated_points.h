#pragma once
// MVS outliers as the building analysis sees them: points with too few neighbours in 3-D (a
// point displaced a metre or more off the surfaces has none near it, a surface point has many).

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace aerial_lift {

// Indices, in order, of the points with at least `neighbours` other points within `radius`.
std::vector<std::size_t> supportedPoints(const std::vector<Eigen::Vector3d>& points, double radius,
                                         std::size_t neighbours);

}  // namespace aerial_lift
