// Excess-of-mass cluster selection, written by hand after McInnes' hdbscan (_hdbscan_tree.pyx:
// compute_stability, get_clusters, epsilon_search, do_labelling, get_probabilities); no Debian
// library offers HDBSCAN.

#include "aerial_lift/cluster/cluster_selection.h"

#include <algorithm>
#include <cmath>

namespace aerial_lift {
namespace {

// The condensed tree's clusters, indexed from 0 (the root).
struct ClusterTree {
  std::vector<int> parent;      // -1 for the root
  std::vector<double> birth;    // lambda at which the cluster appears (0 for the root)
  std::vector<double> death;    // largest lambda of anything leaving the cluster
  std::vector<double> stability;
  std::vector<double> children_stability;  // summed over the child clusters

  int size() const { return static_cast<int>(parent.size()); }
};

ClusterTree analyse(const CondensedTree& tree) {
  const int n = tree.point_count;
  int count = 1;
  for (const CondensedTree::Edge& edge : tree.edges) count = std::max(count, edge.child - n + 1);
  ClusterTree clusters;
  clusters.parent.assign(count, -1);
  clusters.birth.assign(count, 0.0);
  clusters.death.assign(count, 0.0);
  clusters.stability.assign(count, 0.0);
  clusters.children_stability.assign(count, 0.0);
  for (const CondensedTree::Edge& edge : tree.edges) {
    const int parent = edge.parent - n;
    clusters.death[parent] = std::max(clusters.death[parent], edge.lambda);
    if (tree.isCluster(edge.child)) {
      clusters.parent[edge.child - n] = parent;
      clusters.birth[edge.child - n] = edge.lambda;
    }
  }
  for (const CondensedTree::Edge& edge : tree.edges) {
    const int parent = edge.parent - n;
    // lambda == birth contributes nothing, also when both are infinite (duplicate points).
    if (edge.lambda != clusters.birth[parent]) {
      clusters.stability[parent] += (edge.lambda - clusters.birth[parent]) * edge.child_size;
    }
  }
  return clusters;
}

// Excess of mass: a cluster is kept when it is at least as stable as its descendants' best
// selection; the selected clusters are the kept ones without a kept ancestor.
std::vector<char> excessOfMass(ClusterTree& clusters, bool allow_single_cluster) {
  const int count = clusters.size();
  std::vector<char> kept(count, 0);
  const int last = allow_single_cluster ? 0 : 1;
  for (int c = count - 1; c >= last; --c) {
    if (clusters.children_stability[c] > clusters.stability[c]) {
      clusters.stability[c] = clusters.children_stability[c];
    } else {
      kept[c] = 1;
    }
    if (c > 0) clusters.children_stability[clusters.parent[c]] += clusters.stability[c];
  }
  std::vector<char> selected(count, 0);
  std::vector<char> covered(count, 0);  // has a kept ancestor
  for (int c = 0; c < count; ++c) {
    if (c > 0) covered[c] = covered[clusters.parent[c]] || kept[clusters.parent[c]];
    selected[c] = kept[c] && !covered[c];
  }
  return selected;
}

// Replaces each selected cluster born below `epsilon` (in distance) by its nearest ancestor born
// above it (never the root unless allow_single_cluster).
std::vector<char> epsilonSearch(const ClusterTree& clusters, const std::vector<char>& selected,
                                double epsilon, bool allow_single_cluster) {
  const int count = clusters.size();
  const auto epsilonOf = [&](int c) { return 1.0 / clusters.birth[c]; };
  const auto traverseUpwards = [&](int c) {
    while (true) {
      const int parent = clusters.parent[c];
      if (parent == 0) return allow_single_cluster ? 0 : c;
      if (epsilonOf(parent) > epsilon) return parent;
      c = parent;
    }
  };
  std::vector<char> result(count, 0);
  std::vector<char> merged(count, 0);  // chosen by traverseUpwards
  for (int c = 0; c < count; ++c) {
    if (!selected[c]) continue;
    if (epsilonOf(c) >= epsilon) {
      result[c] = 1;
      continue;
    }
    bool processed = false;  // inside a cluster that an earlier traversal chose
    for (int a = clusters.parent[c]; a >= 0 && !processed; a = clusters.parent[a]) {
      processed = merged[a];
    }
    if (processed) continue;
    const int chosen = traverseUpwards(c);
    result[chosen] = merged[chosen] = 1;
  }
  return result;
}

}  // namespace

HdbscanResult selectClusters(const CondensedTree& tree, bool allow_single_cluster,
                             double cluster_selection_epsilon) {
  const int n = tree.point_count;
  HdbscanResult result;
  result.labels.assign(n, -1);
  result.probabilities.assign(n, 0.0f);
  if (tree.edges.empty()) return result;

  ClusterTree clusters = analyse(tree);
  std::vector<char> selected = excessOfMass(clusters, allow_single_cluster);
  const bool only_root = selected[0] != 0;  // then no other cluster is selected
  if (cluster_selection_epsilon != 0.0 && clusters.size() > 1 && !only_root) {
    selected = epsilonSearch(clusters, selected, cluster_selection_epsilon, allow_single_cluster);
  }

  // Cluster numbers in ascending condensed-tree order; unselected clusters pass on their nearest
  // selected ancestor's number, -1 when that would be the (unselected) root.
  std::vector<int> number(clusters.size(), -1);
  std::vector<int> owner;  // number -> cluster
  for (int c = 0; c < clusters.size(); ++c) {
    if (selected[c]) {
      number[c] = static_cast<int>(owner.size());
      owner.push_back(c);
    } else if (c > 0) {
      number[c] = number[clusters.parent[c]];
    }
  }
  result.cluster_count = static_cast<int>(owner.size());

  const bool root_selected = selected[0] != 0;
  const double root_threshold =
      cluster_selection_epsilon != 0.0 ? 1.0 / cluster_selection_epsilon : clusters.death[0];
  for (const CondensedTree::Edge& edge : tree.edges) {
    if (tree.isCluster(edge.child)) continue;
    int label = number[edge.parent - n];
    // The single cluster that is the root keeps only the points that stay to the end.
    if (root_selected && edge.lambda < root_threshold) label = -1;
    result.labels[edge.child] = label;
    if (label < 0) continue;
    const double death = clusters.death[owner[label]];
    result.probabilities[edge.child] =
        death == 0.0 || !std::isfinite(edge.lambda)
            ? 1.0f
            : static_cast<float>(std::min(edge.lambda, death) / death);
  }
  return result;
}

}  // namespace aerial_lift
