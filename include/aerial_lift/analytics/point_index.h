#pragma once
// Nearest-neighbour queries on a 2-D (XY) or 3-D point set (nanoflann k-d tree), as the footprint,
// outlier, roof raster and height steps and the point classifier's neighbourhoods need them.
// Queries are const and may run on several threads at once.

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace aerial_lift {

template <int Dim>
class PointIndex {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;

  // Keeps a reference to `points`, which must outlive the index and stay unchanged.
  explicit PointIndex(const std::vector<Point>& points);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  std::size_t size() const { return points_.size(); }
  // Indices of the min(k, size) nearest points, nearest first (the query point itself when it is
  // in the set), with their distances.
  void nearest(const Point& query, std::size_t k, std::vector<std::size_t>& indices,
               std::vector<double>& distances) const;
  std::vector<std::size_t> nearest(const Point& query, std::size_t k) const;
  // How many points lie within `radius` (the query point itself included when it is in the set).
  std::size_t countWithin(const Point& query, double radius) const;

 private:
  struct Tree;
  const std::vector<Point>& points_;
  std::unique_ptr<Tree> tree_;
};

using PointIndex2d = PointIndex<2>;
using PointIndex3d = PointIndex<3>;

extern template class PointIndex<2>;
extern template class PointIndex<3>;

}  // namespace aerial_lift
