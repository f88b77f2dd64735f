#include "aerial_lift/synth/model_frame.h"

#include <cmath>

#include <Eigen/Geometry>

#include "aerial_lift/synth/hash_random.h"

namespace aerial_lift {

Similarity3 syntheticModelToEnu(std::uint64_t seed) {
  KeyedRandom rng(hashKey(seed, RandomStream::ModelFrame, {0}));
  const double z = rng.uniform(-1, 1), phi = rng.uniform(0, 2 * M_PI);
  const Eigen::Vector3d axis(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
  Similarity3 similarity;
  similarity.scale = kSynthMetresPerModelUnit;
  similarity.rotation = Eigen::AngleAxisd(rng.uniform(0.6, 2.4), axis).toRotationMatrix();
  similarity.translation = Eigen::Vector3d(rng.uniform(-60, 60), rng.uniform(-60, 60), rng.uniform(-20, 20));
  return similarity;
}

CameraPose enuPoseToModel(const Similarity3& m, const Eigen::Matrix3d& enu_rotation, const Eigen::Vector3d& enu_center) {
  // x_enu = s R x_model + t, camera coordinates scale by 1/s into model units.
  CameraPose pose;
  pose.rotation = enu_rotation * m.rotation;
  pose.translation = enu_rotation * (m.translation - enu_center) / m.scale;
  return pose;
}

void modelPoseToEnu(const Similarity3& m, const CameraPose& pose, Eigen::Matrix3d& enu_rotation,
                    Eigen::Vector3d& enu_center) {
  enu_rotation = pose.rotation * m.rotation.transpose();
  const Eigen::Vector3d model_center = -(pose.rotation.transpose() * pose.translation);
  enu_center = m.apply(model_center);
}

}  // namespace aerial_lift
