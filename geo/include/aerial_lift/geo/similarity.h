#pragma once
// A 3D similarity transform x' = s·R·x + t (e.g. the scene's model → ENU alignment from COLMAP's
// model_aligner), with its inverse, composition and validation.

#include <Eigen/Core>

namespace aerial_lift {

struct Similarity3 {
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  static Similarity3 identity() { return {}; }

  Eigen::Vector3d apply(const Eigen::Vector3d& x) const {
    return scale * (rotation * x) + translation;
  }
  Similarity3 inverse() const;
  // The transform that applies `first`, then this one: this(first(x)).
  Similarity3 compose(const Similarity3& first) const;

  // Throws Error with a one-line problem (no file name) unless every value is finite, scale > 0
  // and rotation is orthonormal with determinant +1 (within 1e-6).
  void validate() const;
};

}  // namespace aerial_lift
