#pragma once
// The input of the clustering code: n points (rows) of a few float coordinates each, row-major so
// that one point's coordinates are contiguous (e.g. the instance embeddings of building pixels).

#include <Eigen/Core>

namespace aerial_lift {

using PointMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using PointsRef = Eigen::Ref<const PointMatrix>;

}  // namespace aerial_lift
