#pragma once
// HDBSCAN's density step: core distances and the minimum spanning tree of the mutual-reachability
// graph, max(core(a), core(b), |a - b|), computed with a k-d tree (Boruvka), never a dense matrix.

#include <vector>

#include "aerial_lift/cluster/point_matrix.h"

namespace aerial_lift {

struct MstEdge {
  int a = 0;
  int b = 0;
  float weight = 0.0f;  // mutual-reachability distance
};

// Distance of every point to its min_samples-th nearest other point (McInnes' hdbscan convention:
// the point itself is not counted; min_samples is clamped to n - 1). Throws Error on non-finite
// coordinates or min_samples < 1.
std::vector<float> coreDistances(const PointsRef& points, int min_samples);

// The n - 1 edges of a minimum spanning tree of the mutual-reachability graph, sorted by weight
// (ties in a fixed order, so that the result does not depend on the thread count).
std::vector<MstEdge> mutualReachabilityMst(const PointsRef& points, int min_samples);

}  // namespace aerial_lift
