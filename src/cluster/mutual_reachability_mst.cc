// Boruvka's algorithm on the mutual-reachability graph, written by hand (no Debian library offers
// HDBSCAN or a mutual-reachability MST). Each round, every component looks for its lightest edge to
// another component: its points are tried in ascending core distance (a point cannot do better than
// its own core distance, so the search stops early), first among their k nearest neighbours, then
// with a k-d tree search that skips nodes lying wholly inside the component. Components are
// searched in parallel, each one sequentially, so the result does not depend on scheduling.

#include "aerial_lift/cluster/mutual_reachability_mst.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/union_find.h"
#include "kd_tree.h"

namespace aerial_lift {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

void requireValidInput(const PointsRef& points, int min_samples) {
  if (min_samples < 1) throw Error("HDBSCAN: min_samples must be at least 1");
  if (points.rows() > std::numeric_limits<int>::max() / 2) throw Error("HDBSCAN: too many points");
  if (points.rows() > 0 && points.cols() == 0) throw Error("HDBSCAN: points have no coordinates");
  if (!points.allFinite()) throw Error("HDBSCAN: points contain NaN or infinite coordinates");
}

// The k nearest neighbours (the point itself included) of every point, in tree positions, and the
// squared core distances.
struct Neighbourhoods {
  int k = 0;
  std::vector<int> index;           // n * k, ascending distance
  std::vector<float> distance_sq;   // n * k
  std::vector<float> core_sq;       // n
};

Neighbourhoods findNeighbourhoods(const KdTree& tree, int min_samples) {
  const int n = tree.size();
  Neighbourhoods result;
  result.k = std::min(min_samples, n - 1) + 1;
  const size_t k = static_cast<size_t>(result.k);
  result.index.resize(n * k);
  result.distance_sq.resize(n * k);
  result.core_sq.resize(n);
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& range) {
    std::vector<std::pair<float, int>> nearest;
    nearest.reserve(k);
    for (int p = range.begin(); p < range.end(); ++p) {
      tree.nearest(p, result.k, nearest);
      for (size_t j = 0; j < k; ++j) {
        result.distance_sq[p * k + j] = nearest[j].first;
        result.index[p * k + j] = nearest[j].second;
      }
      result.core_sq[p] = nearest.back().first;
    }
  });
  return result;
}

struct Candidate {
  float weight_sq = kInfinity;
  int from = -1;  // tree positions
  int to = -1;
};

class Boruvka {
 public:
  Boruvka(const KdTree& tree, const Neighbourhoods& neighbourhoods)
      : tree_(tree), hoods_(neighbourhoods), n_(tree.size()), component_(n_, 0), union_find_(n_) {
    std::iota(component_.begin(), component_.end(), 0);
    component_count_ = n_;
    by_core_.resize(n_);
    std::iota(by_core_.begin(), by_core_.end(), 0);
    std::stable_sort(by_core_.begin(), by_core_.end(),
                     [&](int a, int b) { return hoods_.core_sq[a] < hoods_.core_sq[b]; });
    const auto& nodes = tree_.nodes();
    node_min_core_sq_.resize(nodes.size());
    node_component_.resize(nodes.size());
    for (int i = static_cast<int>(nodes.size()) - 1; i >= 0; --i) {
      const KdTree::Node& node = nodes[i];
      float lowest = kInfinity;
      if (node.isLeaf()) {
        for (int p = node.begin; p < node.end; ++p) lowest = std::min(lowest, hoods_.core_sq[p]);
      } else {
        lowest = std::min(node_min_core_sq_[node.left], node_min_core_sq_[node.right]);
      }
      node_min_core_sq_[i] = lowest;
    }
  }

  std::vector<Candidate> run() {
    std::vector<Candidate> edges;
    edges.reserve(n_ > 0 ? n_ - 1 : 0);
    while (component_count_ > 1) {
      const std::vector<Candidate> lightest = lightestEdges();
      for (const Candidate& edge : lightest) {
        if (edge.from < 0) throw Error("HDBSCAN: internal error, a component found no edge");
        if (union_find_.join(edge.from, edge.to)) edges.push_back(edge);
      }
      relabelComponents();
    }
    return edges;
  }

 private:
  std::vector<Candidate> lightestEdges() {
    // The points of each component, contiguous and in ascending core distance.
    std::vector<int> offsets(component_count_ + 1, 0);
    for (int p = 0; p < n_; ++p) ++offsets[component_[p] + 1];
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    std::vector<int> members(n_);
    std::vector<int> cursor(offsets.begin(), offsets.end() - 1);
    for (int p : by_core_) members[cursor[component_[p]]++] = p;

    const auto& nodes = tree_.nodes();
    for (int i = static_cast<int>(nodes.size()) - 1; i >= 0; --i) {
      const KdTree::Node& node = nodes[i];
      int shared = component_[node.begin];
      if (node.isLeaf()) {
        for (int p = node.begin + 1; p < node.end && shared >= 0; ++p) {
          if (component_[p] != shared) shared = -1;
        }
      } else if (node_component_[node.left] != node_component_[node.right]) {
        shared = -1;
      } else {
        shared = node_component_[node.left];
      }
      node_component_[i] = shared;
    }

    std::vector<Candidate> lightest(component_count_);
    tbb::parallel_for(tbb::blocked_range<int>(0, component_count_),
                      [&](const tbb::blocked_range<int>& range) {
                        for (int c = range.begin(); c < range.end(); ++c) {
                          lightest[c] = lightestEdge(c, &members[offsets[c]], &members[offsets[c + 1]]);
                        }
                      });
    return lightest;
  }

  Candidate lightestEdge(int component, const int* begin, const int* end) const {
    Candidate best;
    const size_t k = static_cast<size_t>(hoods_.k);
    for (const int* it = begin; it != end; ++it) {
      const int p = *it;
      const float core_p = hoods_.core_sq[p];
      if (core_p >= best.weight_sq) break;  // later points have larger core distances
      for (size_t j = 0; j < k; ++j) {
        const float distance = hoods_.distance_sq[p * k + j];
        if (distance >= best.weight_sq) break;
        const int q = hoods_.index[p * k + j];
        if (component_[q] == component) continue;
        const float weight = std::max({core_p, hoods_.core_sq[q], distance});
        if (weight < best.weight_sq) best = {weight, p, q};
      }
      // Any point beyond the neighbourhood is at least the core distance away, so the tree can
      // only improve on a neighbour when that neighbour's own core distance made the edge heavier.
      if (core_p < best.weight_sq) search(0, p, component, best);
    }
    return best;
  }

  void search(int node_index, int p, int component, Candidate& best) const {
    const KdTree::Node& node = tree_.nodes()[node_index];
    const float core_p = hoods_.core_sq[p];
    const float* query = tree_.point(p);
    if (node.isLeaf()) {
      for (int q = node.begin; q < node.end; ++q) {
        if (component_[q] == component) continue;
        const float floor = std::max(core_p, hoods_.core_sq[q]);
        if (floor >= best.weight_sq) continue;
        const float weight = std::max(floor, tree_.distanceSquared(query, tree_.point(q)));
        if (weight < best.weight_sq) best = {weight, p, q};
      }
      return;
    }
    int children[2] = {node.left, node.right};
    float bounds[2];
    for (int c = 0; c < 2; ++c) {
      bounds[c] = node_component_[children[c]] == component
                      ? kInfinity
                      : std::max({core_p, node_min_core_sq_[children[c]],
                                  tree_.boxDistanceSquared(children[c], query)});
    }
    if (bounds[1] < bounds[0]) {
      std::swap(children[0], children[1]);
      std::swap(bounds[0], bounds[1]);
    }
    for (int c = 0; c < 2; ++c) {
      if (bounds[c] >= best.weight_sq) return;
      search(children[c], p, component, best);
    }
  }

  void relabelComponents() {
    std::vector<int> dense(n_, -1);
    component_count_ = 0;
    for (int p = 0; p < n_; ++p) {
      int& id = dense[union_find_.find(p)];
      if (id < 0) id = component_count_++;
      component_[p] = id;
    }
  }

  const KdTree& tree_;
  const Neighbourhoods& hoods_;
  int n_;
  std::vector<int> component_;  // per tree position, 0..component_count_-1
  int component_count_ = 0;
  UnionFind union_find_;
  std::vector<int> by_core_;
  std::vector<float> node_min_core_sq_;
  std::vector<int> node_component_;  // -1 when a node's points belong to several components
};

}  // namespace

std::vector<float> coreDistances(const PointsRef& points, int min_samples) {
  requireValidInput(points, min_samples);
  const int n = static_cast<int>(points.rows());
  std::vector<float> result(n, 0.0f);
  if (n < 2) return result;
  const KdTree tree(points);
  const Neighbourhoods hoods = findNeighbourhoods(tree, min_samples);
  for (int p = 0; p < n; ++p) result[tree.originalIndex(p)] = std::sqrt(hoods.core_sq[p]);
  return result;
}

std::vector<MstEdge> mutualReachabilityMst(const PointsRef& points, int min_samples) {
  requireValidInput(points, min_samples);
  if (points.rows() < 2) return {};
  const KdTree tree(points);
  const Neighbourhoods hoods = findNeighbourhoods(tree, min_samples);
  std::vector<MstEdge> edges;
  for (const Candidate& edge : Boruvka(tree, hoods).run()) {
    const int a = tree.originalIndex(edge.from);
    const int b = tree.originalIndex(edge.to);
    edges.push_back({std::min(a, b), std::max(a, b), std::sqrt(edge.weight_sq)});
  }
  std::sort(edges.begin(), edges.end(), [](const MstEdge& x, const MstEdge& y) {
    return std::tie(x.weight, x.a, x.b) < std::tie(y.weight, y.a, y.b);
  });
  return edges;
}

}  // namespace aerial_lift
