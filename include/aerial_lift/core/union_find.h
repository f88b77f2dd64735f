#pragma once
// Disjoint sets over the integers 0..n-1 (union-find with path halving): the connected-component
// bookkeeping of the mask groupings, the ground-plan grouping and the minimum spanning tree.

#include <cstddef>
#include <numeric>
#include <vector>

namespace aerial_lift {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }

  // The root of x's set.
  int find(int x) {
    while (parent_[static_cast<std::size_t>(x)] != x)
      x = parent_[static_cast<std::size_t>(x)] = parent_[static_cast<std::size_t>(parent_[static_cast<std::size_t>(x)])];
    return x;
  }
  // Puts a's set under b's root (which stays the root); false when they were one set already.
  bool join(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent_[static_cast<std::size_t>(a)] = b;
    return true;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace aerial_lift
