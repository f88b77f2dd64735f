// Single linkage and condensing as in Campello et al. 2013 and McInnes' hdbscan (written by hand:
// no Debian library offers HDBSCAN).

#include "aerial_lift/cluster/condensed_tree.h"

#include <cmath>
#include <limits>
#include <numeric>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

// One merge of the single-linkage hierarchy; merge i creates node point_count + i.
struct Merge {
  int left = 0;
  int right = 0;
  float distance = 0.0f;
  int size = 0;
};

std::vector<Merge> singleLinkage(int point_count, const std::vector<MstEdge>& mst) {
  if (static_cast<int>(mst.size()) != point_count - 1) {
    throw Error("HDBSCAN: a spanning tree of " + std::to_string(point_count) +
                " points needs " + std::to_string(point_count - 1) + " edges, got " +
                std::to_string(mst.size()));
  }
  std::vector<int> parent(point_count);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<int> node(parent);            // per union-find root: its hierarchy node
  std::vector<int> size(point_count, 1);    // per union-find root
  const auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<Merge> merges;
  merges.reserve(mst.size());
  for (const MstEdge& edge : mst) {
    if (edge.a < 0 || edge.a >= point_count || edge.b < 0 || edge.b >= point_count) {
      throw Error("HDBSCAN: spanning tree edge refers to a point out of range");
    }
    if (!merges.empty() && edge.weight < merges.back().distance) {
      throw Error("HDBSCAN: spanning tree edges are not sorted by weight");
    }
    const int a = find(edge.a);
    const int b = find(edge.b);
    if (a == b) throw Error("HDBSCAN: spanning tree edges form a cycle");
    merges.push_back({node[a], node[b], edge.weight, size[a] + size[b]});
    parent[b] = a;
    size[a] += size[b];
    node[a] = point_count + static_cast<int>(merges.size()) - 1;
  }
  return merges;
}

}  // namespace

CondensedTree condenseTree(int point_count, const std::vector<MstEdge>& mst, int min_cluster_size) {
  if (min_cluster_size < 2) throw Error("HDBSCAN: min_cluster_size must be at least 2");
  CondensedTree tree;
  tree.point_count = point_count;
  if (point_count < 2) return tree;
  const std::vector<Merge> merges = singleLinkage(point_count, mst);
  const auto sizeOf = [&](int node) {
    return node < point_count ? 1 : merges[node - point_count].size;
  };
  // Every point of a subtree leaves `cluster` at `lambda`.
  std::vector<int> stack;
  const auto shed = [&](int subtree, int cluster, double lambda) {
    stack.assign(1, subtree);
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      if (node < point_count) {
        tree.edges.push_back({cluster, node, lambda, 1});
      } else {
        stack.push_back(merges[node - point_count].right);
        stack.push_back(merges[node - point_count].left);
      }
    }
  };

  // Breadth-first from the root, as the reference numbers clusters in that order; `label` is the
  // condensed cluster a hierarchy node belongs to. Merges at the same distance as their parent
  // are one multi-way split (so the result does not depend on how ties were ordered): `parts`
  // are the pieces a cluster breaks into at one distance.
  const int root = 2 * point_count - 2;
  std::vector<int> label(root + 1, -1);
  label[root] = point_count;
  int next_label = point_count + 1;
  std::vector<int> queue{root};
  std::vector<int> parts, pending;
  for (size_t head = 0; head < queue.size(); ++head) {
    const int node = queue[head];
    const float distance = merges[node - point_count].distance;
    const double lambda =
        distance > 0.0f ? 1.0 / distance : std::numeric_limits<double>::infinity();
    parts.clear();
    pending.assign(1, node);
    while (!pending.empty()) {
      const int part = pending.back();
      pending.pop_back();
      if (part == node || (part >= point_count && merges[part - point_count].distance == distance)) {
        pending.push_back(merges[part - point_count].right);
        pending.push_back(merges[part - point_count].left);
      } else {
        parts.push_back(part);
      }
    }
    int big_parts = 0;
    for (const int part : parts) big_parts += sizeOf(part) >= min_cluster_size;
    const int cluster = label[node];
    for (const int part : parts) {
      if (sizeOf(part) < min_cluster_size) {
        shed(part, cluster, lambda);
        continue;
      }
      if (big_parts > 1) {
        label[part] = next_label++;
        tree.edges.push_back({cluster, label[part], lambda, sizeOf(part)});
      } else {
        label[part] = cluster;  // the cluster just loses the small parts and goes on
      }
      queue.push_back(part);
    }
  }
  return tree;
}

}  // namespace aerial_lift
