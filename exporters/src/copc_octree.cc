#include "aerial_lift/exporters/copc_octree.h"

#include <algorithm>
#include <array>
#include <deque>
#include <numeric>
#include <random>

#include <Eigen/Geometry>

namespace aerial_lift {
namespace {

struct PendingNode {
  CopcVoxelKey key;
  std::vector<std::uint32_t> points;
};

Eigen::Vector3d nodeMinimum(const CopcOctree& tree, const CopcVoxelKey& key) {
  const double size = 2.0 * tree.halfsize / static_cast<double>(1u << key.level);
  return tree.center - Eigen::Vector3d::Constant(tree.halfsize) +
         size * Eigen::Vector3d(key.x, key.y, key.z);
}

int cellOf(double offset, double cell, int cells) {
  return std::clamp(static_cast<int>(offset / cell), 0, cells - 1);
}

}  // namespace

CopcOctree buildCopcOctree(const std::vector<Eigen::Vector3d>& positions,
                           const CopcOctreeOptions& options) {
  CopcOctree tree;
  if (positions.empty()) return tree;
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : positions) box.extend(p);
  tree.center = box.center();
  // A little more than half the largest side, so that no point lies on the cube's far faces.
  tree.halfsize = std::max(0.5 * box.sizes().maxCoeff() * (1.0 + 1e-9), 1e-3);
  tree.spacing = 2.0 * tree.halfsize / options.grid_cells;

  std::vector<std::uint32_t> order(positions.size());
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(options.seed));

  const int cells = options.grid_cells;
  std::vector<bool> taken(static_cast<std::size_t>(cells) * cells * cells, false);
  std::vector<std::size_t> taken_cells;
  std::deque<PendingNode> queue;
  queue.push_back({CopcVoxelKey{}, std::move(order)});
  while (!queue.empty()) {
    PendingNode pending = std::move(queue.front());
    queue.pop_front();
    CopcNode node{pending.key, {}};
    if (pending.points.size() <= options.leaf_points || pending.key.level >= options.max_level) {
      node.points = std::move(pending.points);
      tree.nodes.push_back(std::move(node));
      continue;
    }
    const Eigen::Vector3d minimum = nodeMinimum(tree, pending.key);
    const double size = 2.0 * tree.halfsize / static_cast<double>(1u << pending.key.level);
    const double cell = size / cells;
    std::array<std::vector<std::uint32_t>, 8> children;
    for (const std::uint32_t index : pending.points) {
      const Eigen::Vector3d offset = positions[index] - minimum;
      std::array<int, 3> c{};
      for (int a = 0; a < 3; ++a) c[a] = cellOf(offset[a], cell, cells);
      const std::size_t flat = (static_cast<std::size_t>(c[2]) * cells + c[1]) * cells + c[0];
      if (!taken[flat]) {
        taken[flat] = true;
        taken_cells.push_back(flat);
        node.points.push_back(index);
        continue;
      }
      const int octant = (c[0] >= cells / 2 ? 1 : 0) | (c[1] >= cells / 2 ? 2 : 0) | (c[2] >= cells / 2 ? 4 : 0);
      children[octant].push_back(index);
    }
    for (const std::size_t flat : taken_cells) taken[flat] = false;
    taken_cells.clear();
    tree.nodes.push_back(std::move(node));
    for (int octant = 0; octant < 8; ++octant) {
      if (children[octant].empty()) continue;
      const CopcVoxelKey& k = pending.key;
      queue.push_back({CopcVoxelKey{k.level + 1, 2 * k.x + (octant & 1), 2 * k.y + ((octant >> 1) & 1),
                                    2 * k.z + ((octant >> 2) & 1)},
                       std::move(children[octant])});
    }
  }
  return tree;
}

}  // namespace aerial_lift
