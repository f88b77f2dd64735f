#pragma once
// A COLMAP sparse reconstruction: cameras, registered images (poses and 2-D observations) and 3-D
// points with their tracks. Poses are COLMAP's: x_camera = R(q) * x_world + t.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "aerial_lift/pointcloud/point_chunk.h"
#include "aerial_lift/scene/camera.h"

namespace aerial_lift {

constexpr std::uint64_t kInvalidPoint3DId = ~std::uint64_t{0};

struct Observation {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  std::uint64_t point3D_id = kInvalidPoint3DId;
};

struct Image {
  std::uint32_t id = 0;
  std::string name;
  std::uint32_t camera_id = 0;
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // world -> camera
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();         // world -> camera
  std::vector<Observation> observations;

  Eigen::Matrix3d rotationMatrix() const { return rotation.normalized().toRotationMatrix(); }
  // Projection centre in world coordinates.
  Eigen::Vector3d center() const { return -(rotationMatrix().transpose() * translation); }
};

struct TrackElement {
  std::uint32_t image_id = 0;
  std::uint32_t point2D_index = 0;
};

struct Point3D {
  std::uint64_t id = 0;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Rgb8 color{0, 0, 0};
  double error = 0.0;
  std::vector<TrackElement> track;
};

struct SparseModel {
  std::map<std::uint32_t, Camera> cameras;
  std::map<std::uint32_t, Image> images;
  std::map<std::uint64_t, Point3D> points;
};

// The mean reprojection error over every observation of every point (COLMAP's model_analyzer
// figure), pixels; 0 for a model without observations.
double meanReprojectionError(const SparseModel& model);
// Observations of all points.
std::size_t observationCount(const SparseModel& model);

// True when both models hold the same cameras, images, observations and points (values equal
// within `tolerance`).
bool sameModel(const SparseModel& a, const SparseModel& b, double tolerance, std::string* difference);

}  // namespace aerial_lift
