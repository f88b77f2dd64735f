#include "aerial_lift/cluster/centroids.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>
#include <string>

#include "aerial_lift/core/error.h"

namespace aerial_lift {

PointMatrix computeCentroids(const PointsRef& points, const std::vector<int>& labels) {
  if (static_cast<Eigen::Index>(labels.size()) != points.rows()) {
    throw Error("centroids: " + std::to_string(labels.size()) + " labels for " +
                std::to_string(points.rows()) + " points");
  }
  if (!points.allFinite()) throw Error("centroids: points contain NaN or infinite coordinates");
  int count = 0;
  for (const int label : labels) {
    if (label < -1) throw Error("centroids: invalid label " + std::to_string(label));
    count = std::max(count, label + 1);
  }
  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(count, points.cols());
  std::vector<int> sizes(count, 0);
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0) continue;
    sums.row(labels[i]) += points.row(static_cast<Eigen::Index>(i)).cast<double>();
    ++sizes[labels[i]];
  }
  for (int c = 0; c < count; ++c) {
    if (sizes[c] == 0) throw Error("centroids: cluster " + std::to_string(c) + " has no point");
    sums.row(c) /= sizes[c];
  }
  return sums.cast<float>();
}

std::vector<int> nearestCentroid(const PointsRef& points, const PointsRef& centroids) {
  if (centroids.rows() > 0 && centroids.cols() != points.cols()) {
    throw Error("centroids: " + std::to_string(centroids.cols()) + "-D centroids for " +
                std::to_string(points.cols()) + "-D points");
  }
  if (!points.allFinite() || !centroids.allFinite()) {
    throw Error("centroids: coordinates contain NaN or infinite values");
  }
  const Eigen::Index n = points.rows();
  std::vector<int> result(n, -1);
  if (centroids.rows() == 0) return result;
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 1024),
                    [&](const tbb::blocked_range<Eigen::Index>& range) {
                      for (Eigen::Index i = range.begin(); i < range.end(); ++i) {
                        float best = std::numeric_limits<float>::infinity();
                        for (Eigen::Index c = 0; c < centroids.rows(); ++c) {
                          const float distance = (centroids.row(c) - points.row(i)).squaredNorm();
                          if (distance < best) {
                            best = distance;
                            result[i] = static_cast<int>(c);
                          }
                        }
                      }
                    });
  return result;
}

std::vector<int> assignToNearestCentroid(const PointsRef& points, const std::vector<int>& labels) {
  return nearestCentroid(points, computeCentroids(points, labels));
}

}  // namespace aerial_lift
