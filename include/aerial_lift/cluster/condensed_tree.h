#pragma once
// HDBSCAN's condensed cluster tree: the single-linkage hierarchy of the mutual-reachability MST
// with every split that sheds fewer than min_cluster_size points read as points falling out.

#include <vector>

#include "aerial_lift/cluster/mutual_reachability_mst.h"

namespace aerial_lift {

// Numbered as in McInnes' hdbscan: nodes below point_count are points, clusters are numbered from
// point_count (the root) upwards, a child cluster always above its parent.
struct CondensedTree {
  struct Edge {
    int parent = 0;
    int child = 0;
    double lambda = 0.0;  // 1 / distance at which the child leaves the parent (inf for 0)
    int child_size = 1;
  };

  int point_count = 0;
  std::vector<Edge> edges;

  bool isCluster(int node) const { return node >= point_count; }
};

// `mst` holds the point_count - 1 edges of a spanning tree sorted by weight (as
// mutualReachabilityMst returns them); throws Error otherwise, or for min_cluster_size < 2.
// Unlike McInnes' hdbscan, merges at one distance form one multi-way split, so that ties (e.g.
// duplicate points) give a result that does not depend on the order of equal-weight edges.
CondensedTree condenseTree(int point_count, const std::vector<MstEdge>& mst, int min_cluster_size);

}  // namespace aerial_lift
