#pragma once
// The linear-assignment field's buildings: one slot may hold several buildings far apart (there are
// fewer slots than buildings in a city), so the surface points of each slot are split into the
// pieces that touch on the ground plan. Each piece becomes an instance prototype of its own.

#include <Eigen/Core>
#include <vector>

namespace aerial_lift {

// Labels 0..n-1 for the connected pieces of every group (points of one group closer than about
// two cells on the ground plan are connected), -1 for pieces of fewer than `min_points` points and
// for points of group -1. `xy`: ENU metres; `cell_m` > 0.
std::vector<int> splitGroupsSpatially(const std::vector<Eigen::Vector2d>& xy, const std::vector<int>& groups,
                                      double cell_m, int min_points);

}  // namespace aerial_lift
