#pragma once
// Planar roof faces detected in a building's roof points: CGAL Shape_detection region growing
// (least-squares plane fit, k nearest neighbours, seeds ordered by local planarity), near-coplanar
// regions merged, every plane refitted to its inliers.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace aerial_lift {

struct RoofPlaneOptions {
  double distance_m = 0.3;        // largest point-to-plane distance inside a region
  double angle_deg = 20.0;        // largest angle between a point's normal and its region's plane
  std::size_t neighbours = 12;    // k of the 3-D neighbourhood the regions grow through
  std::size_t min_points = 15;    // smaller regions are not planes
  double merge_angle_deg = 5.0;   // regions this parallel whose inliers lie within distance_m of
                                  // each other's plane are one plane
  std::size_t max_planes = 16;    // the best-supported planes are kept
};

struct DetectedPlane {
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();  // a x + b y + c z + d = 0, (a, b, c) unit, c > 0
  std::vector<std::size_t> inliers;                 // indices into the roof points
};

// Planes by decreasing support. Normals need not be oriented; their length must not be zero.
std::vector<DetectedPlane> detectRoofPlanes(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<Eigen::Vector3f>& normals,
                                            const RoofPlaneOptions& options = {});

// Height of the plane above (x, y); the plane must not be vertical.
double planeZ(const Eigen::Vector4d& plane, const Eigen::Vector2d& xy);
// Angle of the plane to the horizontal, degrees.
double slopeDegrees(const Eigen::Vector4d& plane);
// Least-squares plane through the points (c >= 0).
Eigen::Vector4d fitPlane(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& indices);

}  // namespace aerial_lift
