#include "aerial_lift/analytics/roof_planes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing_on_point_set.h>
#include <CGAL/property_map.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace aerial_lift {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using PointWithNormal = std::pair<Kernel::Point_3, Kernel::Vector_3>;
using Input = std::vector<PointWithNormal>;
using PointMap = CGAL::First_of_pair_property_map<PointWithNormal>;
using NormalMap = CGAL::Second_of_pair_property_map<PointWithNormal>;
using NeighborQuery = CGAL::Shape_detection::Point_set::K_neighbor_query<Kernel, Input, PointMap>;
using RegionType = CGAL::Shape_detection::Point_set::Least_squares_plane_fit_region<Kernel, Input, PointMap, NormalMap>;
using Sorting = CGAL::Shape_detection::Point_set::Least_squares_plane_fit_sorting<Kernel, Input, NeighborQuery, PointMap>;
using RegionGrowing = CGAL::Shape_detection::Region_growing<Input, NeighborQuery, RegionType, Sorting::Seed_map>;

double medianDistance(const Eigen::Vector4d& plane, const std::vector<Eigen::Vector3d>& points,
                      const std::vector<std::size_t>& indices) {
  std::vector<double> distances;
  distances.reserve(indices.size());
  for (std::size_t i : indices) distances.push_back(std::abs(plane.head<3>().dot(points[i]) + plane[3]));
  auto middle = distances.begin() + static_cast<std::ptrdiff_t>(distances.size() / 2);
  std::nth_element(distances.begin(), middle, distances.end());
  return *middle;
}

bool samePlane(const DetectedPlane& a, const DetectedPlane& b, const std::vector<Eigen::Vector3d>& points,
               const RoofPlaneOptions& options) {
  const double cos_angle = std::abs(a.plane.head<3>().dot(b.plane.head<3>()));
  if (cos_angle < std::cos(options.merge_angle_deg * M_PI / 180.0)) return false;
  return medianDistance(a.plane, points, b.inliers) <= options.distance_m &&
         medianDistance(b.plane, points, a.inliers) <= options.distance_m;
}

}  // namespace

double planeZ(const Eigen::Vector4d& plane, const Eigen::Vector2d& xy) {
  return -(plane[0] * xy.x() + plane[1] * xy.y() + plane[3]) / plane[2];
}

double slopeDegrees(const Eigen::Vector4d& plane) {
  return std::acos(std::clamp(std::abs(plane[2]), 0.0, 1.0)) * 180.0 / M_PI;
}

Eigen::Vector4d fitPlane(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& indices) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i : indices) mean += points[i];
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i : indices) {
    const Eigen::Vector3d d = points[i] - mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();
  if (normal.z() < 0) normal = -normal;
  return {normal.x(), normal.y(), normal.z(), -normal.dot(mean)};
}

std::vector<DetectedPlane> detectRoofPlanes(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<Eigen::Vector3f>& normals,
                                            const RoofPlaneOptions& options) {
  if (points.size() < std::max<std::size_t>(options.min_points, 3)) return {};
  // Relative to the centroid: CGAL's fits work in double, and ENU coordinates may be large.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  Input input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d p = points[i] - centre;
    const Eigen::Vector3f& n = normals[i];
    input.emplace_back(Kernel::Point_3(p.x(), p.y(), p.z()), Kernel::Vector_3(n.x(), n.y(), n.z()));
  }
  NeighborQuery neighbours(input, options.neighbours, PointMap());
  RegionType region(input, options.distance_m, options.angle_deg, options.min_points, PointMap(), NormalMap());
  Sorting sorting(input, neighbours, PointMap());
  sorting.sort();
  RegionGrowing growing(input, neighbours, region, sorting.seed_map());
  std::vector<std::vector<std::size_t>> regions;
  growing.detect(std::back_inserter(regions));

  std::vector<DetectedPlane> planes;
  for (auto& inliers : regions) {
    DetectedPlane plane;
    plane.inliers = std::move(inliers);
    plane.plane = fitPlane(points, plane.inliers);
    planes.push_back(std::move(plane));
  }
  // Merge greedily, largest first, refitting after every merge.
  auto by_support = [](const DetectedPlane& a, const DetectedPlane& b) { return a.inliers.size() > b.inliers.size(); };
  std::sort(planes.begin(), planes.end(), by_support);
  for (std::size_t i = 0; i < planes.size(); ++i)
    for (std::size_t j = i + 1; j < planes.size();) {
      if (samePlane(planes[i], planes[j], points, options)) {
        planes[i].inliers.insert(planes[i].inliers.end(), planes[j].inliers.begin(), planes[j].inliers.end());
        planes[i].plane = fitPlane(points, planes[i].inliers);
        planes.erase(planes.begin() + static_cast<std::ptrdiff_t>(j));
        j = i + 1;
      } else {
        ++j;
      }
    }
  std::sort(planes.begin(), planes.end(), by_support);
  if (planes.size() > options.max_planes) planes.resize(options.max_planes);
  for (DetectedPlane& plane : planes) std::sort(plane.inliers.begin(), plane.inliers.end());
  return planes;
}

}  // namespace aerial_lift
