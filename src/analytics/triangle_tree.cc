#include "triangle_tree.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

namespace aerial_lift {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<Kernel::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Kernel::Point_3 point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

struct TriangleTree::Impl {
  Triangles triangles;
  Tree tree;
};

TriangleTree::TriangleTree(const std::vector<const BuildingMesh*>& meshes) : impl_(std::make_unique<Impl>()) {
  for (const BuildingMesh* mesh : meshes)
    for (const auto& t : mesh->triangles) {
      const Kernel::Triangle_3 triangle(point(mesh->vertices[t[0]]), point(mesh->vertices[t[1]]), point(mesh->vertices[t[2]]));
      if (!triangle.is_degenerate()) impl_->triangles.push_back(triangle);
    }
  impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
  if (impl_->triangles.empty()) return;
  // Both search structures are built now, not lazily by the first (possibly concurrent) query.
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
}

TriangleTree::~TriangleTree() = default;

bool TriangleTree::empty() const { return impl_->triangles.empty(); }

double TriangleTree::squaredDistance(const Eigen::Vector3d& p) const { return impl_->tree.squared_distance(point(p)); }

bool TriangleTree::blocks(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  return impl_->tree.do_intersect(Kernel::Segment_3(point(a), point(b)));
}

}  // namespace aerial_lift
