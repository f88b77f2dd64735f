#pragma once
// Building meshes as one CGAL AABB tree of triangles, for the two queries the quality figures make:
// the distance from a point to the nearest surface (fit errors) and whether a sight line is blocked
// (what the photos see).

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/analytics/building.h"

namespace aerial_lift {

class TriangleTree {
 public:
  // The triangles of every mesh (the meshes need not outlive the tree).
  explicit TriangleTree(const std::vector<const BuildingMesh*>& meshes);
  ~TriangleTree();
  TriangleTree(const TriangleTree&) = delete;
  TriangleTree& operator=(const TriangleTree&) = delete;

  bool empty() const;
  // Squared distance to the nearest triangle; the tree must not be empty.
  double squaredDistance(const Eigen::Vector3d& point) const;
  // Whether the segment from `a` to `b` meets any triangle.
  bool blocks(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aerial_lift
