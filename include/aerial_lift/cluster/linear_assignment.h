#pragma once
// Minimum-cost linear assignment (Hungarian matching), e.g. Panoptic Lifting's matching of K
// predicted instance slots to a view's ground-truth masks.

#include <vector>

#include <Eigen/Core>

namespace aerial_lift {

// For each row, its column in a minimum-total-cost assignment of min(rows, cols) pairs, or -1 for
// rows left over when rows > cols. Throws Error on NaN or infinite costs.
std::vector<int> solveLinearAssignment(const Eigen::MatrixXd& cost);

}  // namespace aerial_lift
