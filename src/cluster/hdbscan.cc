// HDBSCAN written by hand (no Debian package provides it, in C++ or otherwise): core distances and
// the mutual-reachability MST, the condensed tree, then excess-of-mass selection.

#include "aerial_lift/cluster/hdbscan.h"

#include <cmath>
#include <limits>

#include "aerial_lift/cluster/cluster_selection.h"
#include "aerial_lift/cluster/condensed_tree.h"
#include "aerial_lift/cluster/mutual_reachability_mst.h"
#include "aerial_lift/core/error.h"

namespace aerial_lift {

HdbscanResult hdbscan(const PointsRef& points, const HdbscanOptions& options) {
  if (options.min_cluster_size < 2) throw Error("HDBSCAN: min_cluster_size must be at least 2");
  if (options.min_samples < 0) throw Error("HDBSCAN: min_samples must not be negative");
  if (!std::isfinite(options.cluster_selection_epsilon) || options.cluster_selection_epsilon < 0) {
    throw Error("HDBSCAN: cluster_selection_epsilon must be a finite distance >= 0");
  }
  if (!points.allFinite()) throw Error("HDBSCAN: points contain NaN or infinite coordinates");
  if (points.rows() > std::numeric_limits<int>::max() / 2) throw Error("HDBSCAN: too many points");
  const int n = static_cast<int>(points.rows());
  if (n < options.min_cluster_size) {
    HdbscanResult noise;
    noise.labels.assign(n, -1);
    noise.probabilities.assign(n, 0.0f);
    return noise;
  }
  const int min_samples = options.min_samples > 0 ? options.min_samples : options.min_cluster_size;
  const CondensedTree tree =
      condenseTree(n, mutualReachabilityMst(points, min_samples), options.min_cluster_size);
  return selectClusters(tree, options.allow_single_cluster, options.cluster_selection_epsilon);
}

}  // namespace aerial_lift
