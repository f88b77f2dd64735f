#pragma once
// The k-d tree behind HDBSCAN's core distances and Boruvka queries (internal to src/cluster):
// bounding boxes per node, points stored contiguously in tree order.

#include <utility>
#include <vector>

#include "aerial_lift/cluster/point_matrix.h"

namespace aerial_lift {

class KdTree {
 public:
  // Points [begin, end) of the tree order; a leaf has left == right == -1. Children come after
  // their parent in nodes(), so a reverse sweep visits children before parents.
  struct Node {
    int begin = 0;
    int end = 0;
    int left = -1;
    int right = -1;
    bool isLeaf() const { return left < 0; }
  };

  explicit KdTree(const PointsRef& points);

  int size() const { return static_cast<int>(original_.size()); }
  int dim() const { return dim_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  // Points are addressed by their position in tree order, where each node's points are contiguous.
  const float* point(int position) const { return &coords_[static_cast<size_t>(position) * dim_]; }
  int originalIndex(int position) const { return original_[position]; }

  float distanceSquared(const float* a, const float* b) const;
  float boxDistanceSquared(int node, const float* query) const;

  // The k nearest points to the point at `position` (itself included), ascending by squared
  // distance; ties are resolved by the (fixed) traversal order.
  void nearest(int position, int k, std::vector<std::pair<float, int>>& result) const;

 private:
  int build(int begin, int end, std::vector<int>& order, const PointsRef& points);
  void searchNearest(int node, const float* query, size_t k,
                     std::vector<std::pair<float, int>>& heap) const;

  int dim_ = 0;
  std::vector<float> coords_;  // tree order, row-major
  std::vector<int> original_;  // tree position -> row of the input
  std::vector<Node> nodes_;
  std::vector<float> low_;   // per node, dim_ values: bounding box
  std::vector<float> high_;
};

}  // namespace aerial_lift
