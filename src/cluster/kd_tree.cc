// Written by hand rather than using nanoflann: Boruvka needs per-node data (component ids, minimum
// core distances) that nanoflann's nodes cannot carry, and nanoflann's k-NN search descends into
// every node at distance <= the current k-th distance, which is quadratic on duplicate points.

#include "kd_tree.h"

#include <algorithm>

namespace aerial_lift {
namespace {
constexpr int kLeafSize = 16;
}  // namespace

KdTree::KdTree(const PointsRef& points) : dim_(static_cast<int>(points.cols())) {
  const int n = static_cast<int>(points.rows());
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  nodes_.reserve(2 * (n / kLeafSize + 1));
  if (n > 0) build(0, n, order, points);
  original_ = std::move(order);
  coords_.resize(static_cast<size_t>(n) * dim_);
  for (int i = 0; i < n; ++i) {
    std::copy_n(points.row(original_[i]).data(), dim_, &coords_[static_cast<size_t>(i) * dim_]);
  }
}

int KdTree::build(int begin, int end, std::vector<int>& order, const PointsRef& points) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({begin, end, -1, -1});
  low_.resize(low_.size() + dim_);
  high_.resize(high_.size() + dim_);
  float* low = &low_[static_cast<size_t>(index) * dim_];
  float* high = &high_[static_cast<size_t>(index) * dim_];
  for (int d = 0; d < dim_; ++d) low[d] = high[d] = points(order[begin], d);
  for (int i = begin + 1; i < end; ++i) {
    for (int d = 0; d < dim_; ++d) {
      low[d] = std::min(low[d], points(order[i], d));
      high[d] = std::max(high[d], points(order[i], d));
    }
  }
  if (end - begin <= kLeafSize) return index;

  int split = 0;
  for (int d = 1; d < dim_; ++d) {
    if (high[d] - low[d] > high[split] - low[split]) split = d;
  }
  // Split at the median position (not value), so that the tree stays balanced on duplicates.
  const int middle = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                   [&](int a, int b) { return points(a, split) < points(b, split); });
  const int left = build(begin, middle, order, points);
  const int right = build(middle, end, order, points);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

float KdTree::distanceSquared(const float* a, const float* b) const {
  float sum = 0.0f;
  for (int d = 0; d < dim_; ++d) {
    const float diff = a[d] - b[d];
    sum += diff * diff;
  }
  return sum;
}

float KdTree::boxDistanceSquared(int node, const float* query) const {
  const float* low = &low_[static_cast<size_t>(node) * dim_];
  const float* high = &high_[static_cast<size_t>(node) * dim_];
  float sum = 0.0f;
  for (int d = 0; d < dim_; ++d) {
    const float outside = std::max({low[d] - query[d], query[d] - high[d], 0.0f});
    sum += outside * outside;
  }
  return sum;
}

void KdTree::nearest(int position, int k, std::vector<std::pair<float, int>>& result) const {
  result.clear();
  searchNearest(0, point(position), static_cast<size_t>(k), result);
  std::sort_heap(result.begin(), result.end());
}

void KdTree::searchNearest(int node_index, const float* query, size_t k,
                           std::vector<std::pair<float, int>>& heap) const {
  const Node& node = nodes_[node_index];
  if (node.isLeaf()) {
    for (int i = node.begin; i < node.end; ++i) {
      const float distance = distanceSquared(query, point(i));
      if (heap.size() < k) {
        heap.emplace_back(distance, i);
        std::push_heap(heap.begin(), heap.end());
      } else if (distance < heap.front().first) {
        std::pop_heap(heap.begin(), heap.end());
        heap.back() = {distance, i};
        std::push_heap(heap.begin(), heap.end());
      }
    }
    return;
  }
  const float left_distance = boxDistanceSquared(node.left, query);
  const float right_distance = boxDistanceSquared(node.right, query);
  const bool left_first = left_distance <= right_distance;
  const int children[2] = {left_first ? node.left : node.right, left_first ? node.right : node.left};
  const float distances[2] = {std::min(left_distance, right_distance),
                              std::max(left_distance, right_distance)};
  for (int c = 0; c < 2; ++c) {
    if (heap.size() == k && distances[c] >= heap.front().first) return;
    searchNearest(children[c], query, k, heap);
  }
}

}  // namespace aerial_lift
