#include "aerial_lift/geo/similarity.h"

#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "aerial_lift/core/error.h"

namespace aerial_lift {

Similarity3 Similarity3::inverse() const {
  Similarity3 inverted;
  inverted.scale = 1.0 / scale;
  inverted.rotation = rotation.transpose();
  inverted.translation = -(inverted.scale * (inverted.rotation * translation));
  return inverted;
}

Similarity3 Similarity3::compose(const Similarity3& first) const {
  Similarity3 combined;
  combined.scale = scale * first.scale;
  combined.rotation = rotation * first.rotation;
  combined.translation = scale * (rotation * first.translation) + translation;
  return combined;
}

void Similarity3::validate() const {
  constexpr double kTolerance = 1e-6;
  if (!std::isfinite(scale) || !rotation.allFinite() || !translation.allFinite())
    throw Error("similarity has a non-finite value");
  if (!(scale > 0)) {
    std::ostringstream message;
    message << "similarity scale must be > 0 (got " << scale << ")";
    throw Error(message.str());
  }
  const double orthogonality_error =
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality_error > kTolerance) {
    std::ostringstream message;
    message << "rotation is not orthonormal (max |R^T R - I| = " << orthogonality_error << ")";
    throw Error(message.str());
  }
  const double determinant = rotation.determinant();
  if (std::abs(determinant - 1.0) > kTolerance) {
    std::ostringstream message;
    message << "rotation has determinant " << determinant << " (a reflection); it must be +1";
    throw Error(message.str());
  }
}

}  // namespace aerial_lift
