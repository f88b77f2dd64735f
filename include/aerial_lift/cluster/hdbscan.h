#pragma once
// HDBSCAN density clustering (Campello et al. 2013), behaving as McInnes' hdbscan library with
// excess-of-mass selection; used to turn rendered instance embeddings into building instances.

#include <vector>

#include "aerial_lift/cluster/point_matrix.h"

namespace aerial_lift {

struct HdbscanOptions {
  int min_cluster_size = 50;
  int min_samples = 0;  // 0 = min_cluster_size
  bool allow_single_cluster = false;
  double cluster_selection_epsilon = 0.0;  // clusters split below this distance are merged
};

struct HdbscanResult {
  std::vector<int> labels;           // -1 = noise, clusters 0..cluster_count-1
  std::vector<float> probabilities;  // membership strength in [0, 1]; 0 for noise
  int cluster_count = 0;
};

// Throws Error on NaN or infinite coordinates and on invalid options (min_cluster_size < 2,
// min_samples < 0, negative or non-finite epsilon). Fewer points than min_cluster_size: all noise.
// Differs from the reference only where merges tie (see condenseTree).
HdbscanResult hdbscan(const PointsRef& points, const HdbscanOptions& options);

}  // namespace aerial_lift
