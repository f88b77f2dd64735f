#include "aerial_lift/analytics/point_index.h"

#include <cmath>
#include <utility>

#include <nanoflann.hpp>

namespace aerial_lift {

namespace {

// nanoflann's dataset adaptor over a vector of points.
template <int Dim>
struct Cloud {
  const std::vector<Eigen::Matrix<double, Dim, 1>>& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t index, std::size_t dim) const { return points[index][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

}  // namespace

template <int Dim>
struct PointIndex<Dim>::Tree {
  using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud<Dim>, double>,
                                                     Cloud<Dim>, Dim, std::size_t>;
  explicit Tree(const std::vector<Point>& points)
      : cloud{points}, index(Dim, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    if (!points.empty()) index.buildIndex();
  }
  Cloud<Dim> cloud;
  KdTree index;
};

template <int Dim>
PointIndex<Dim>::PointIndex(const std::vector<Point>& points) : points_(points), tree_(std::make_unique<Tree>(points)) {}

template <int Dim>
PointIndex<Dim>::~PointIndex() = default;

template <int Dim>
void PointIndex<Dim>::nearest(const Point& query, std::size_t k, std::vector<std::size_t>& indices,
                              std::vector<double>& distances) const {
  k = std::min(k, points_.size());
  indices.resize(k);
  distances.resize(k);
  if (k == 0) return;
  const std::size_t found = tree_->index.knnSearch(query.data(), k, indices.data(), distances.data());
  indices.resize(found);
  distances.resize(found);
  for (double& d : distances) d = std::sqrt(d);
}

template <int Dim>
std::vector<std::size_t> PointIndex<Dim>::nearest(const Point& query, std::size_t k) const {
  std::vector<std::size_t> indices;
  std::vector<double> distances;
  nearest(query, k, indices, distances);
  return indices;
}

template <int Dim>
std::size_t PointIndex<Dim>::countWithin(const Point& query, double radius) const {
  if (points_.empty()) return 0;
  std::vector<std::pair<std::size_t, double>> matches;
  nanoflann::SearchParams params;
  params.sorted = false;
  return tree_->index.radiusSearch(query.data(), radius * radius, matches, params);
}

template class PointIndex<2>;
template class PointIndex<3>;

}  // namespace aerial_lift
