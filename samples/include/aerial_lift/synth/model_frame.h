#pragma once
// The COLMAP model frame of a synthetic scene: a non-trivial similarity to ENU (a general 3-D
// rotation, 0.25 m per model unit and an offset, written to geo.json as "model_to_enu"), as real
// COLMAP models are arbitrarily oriented and scaled; and camera poses converted between frames.

#include <cstdint>

#include <Eigen/Core>

#include "aerial_lift/geo/similarity.h"

namespace aerial_lift {

inline constexpr double kSynthMetresPerModelUnit = 0.25;

Similarity3 syntheticModelToEnu(std::uint64_t seed);

// A world-to-camera pose: x_cam = rotation · x_world + translation.
struct CameraPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

// Model-frame pose (camera coordinates in model units) of a camera given in ENU by its rotation
// (ENU -> camera) and centre; and back.
CameraPose enuPoseToModel(const Similarity3& model_to_enu, const Eigen::Matrix3d& enu_rotation,
                          const Eigen::Vector3d& enu_center);
void modelPoseToEnu(const Similarity3& model_to_enu, const CameraPose& model_pose,
                    Eigen::Matrix3d& enu_rotation, Eigen::Vector3d& enu_center);

}  // namespace aerial_lift
