#pragma once
// The octree of a COPC file: a cube around the points, split into octants level by level; each
// node keeps one point per cell of a grid of its own (128 cells a side, so the spacing halves with
// each level) and hands the rest to its children. Points are taken in a fixed pseudo-random order,
// so that the points a node keeps are an even subsample of its cube, at every level.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace aerial_lift {

struct CopcVoxelKey {
  std::int32_t level = 0, x = 0, y = 0, z = 0;
};

struct CopcNode {
  CopcVoxelKey key;
  std::vector<std::uint32_t> points;  // indices into the positions, in the order they were taken
};

struct CopcOctreeOptions {
  int grid_cells = 128;              // a node's grid, per axis
  std::size_t leaf_points = 100000;  // a node with no more points than this keeps them all
  int max_level = 16;                // the deepest level keeps every point that reaches it
  std::uint32_t seed = 1;            // of the order in which points are taken
};

struct CopcOctree {
  Eigen::Vector3d center{0.0, 0.0, 0.0};
  double halfsize = 0.0;
  double spacing = 0.0;  // the root's cell size
  std::vector<CopcNode> nodes;  // parents before children; only nodes that hold points
};

// Every point lands in exactly one node.
CopcOctree buildCopcOctree(const std::vector<Eigen::Vector3d>& positions,
                           const CopcOctreeOptions& options = {});

}  // namespace aerial_lift
