#pragma once
// Contrastive Lift's last step: every embedding (noise included) takes the label of the nearest
// cluster centroid, so that each building pixel gets an instance.

#include <vector>

#include "aerial_lift/cluster/point_matrix.h"

namespace aerial_lift {

// Row c: the mean of the points labelled c, for c in 0..max label (-1 = noise is skipped).
// Throws Error when labels and points differ in count, a label is below -1, or a label in
// 0..max label has no point.
PointMatrix computeCentroids(const PointsRef& points, const std::vector<int>& labels);

// For each point the index of its nearest centroid (the lowest on ties); -1 when there is none.
// Throws Error when dimensions differ or coordinates are not finite.
std::vector<int> nearestCentroid(const PointsRef& points, const PointsRef& centroids);

// nearestCentroid(points, computeCentroids(points, labels)).
std::vector<int> assignToNearestCentroid(const PointsRef& points, const std::vector<int>& labels);

}  // namespace aerial_lift
