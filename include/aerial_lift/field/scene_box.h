#pragma once
// The box the fields live in (DESIGN.md §7), in ENU metres: the robust horizontal extent of the
// dense MVS points (0.5-99.5 percentiles) plus a margin, grown over the ground the photos' borders
// see (a survey's edge photos look beyond its points), and the vertical range from the lowest
// ground to the highest roof plus 10 m. Positions are normalised per axis to [0,1]^3 for the
// encodings; distances along rays stay in metres (the paper's thresholds are in metres).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>

namespace aerial_lift {

class Scene;

struct SceneBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Ones();

  Eigen::Vector3d extent() const { return max - min; }
  double longestSide() const { return extent().maxCoeff(); }
  Eigen::Vector3f normalize(const Eigen::Vector3d& enu) const {
    return ((enu - min).cwiseQuotient(extent())).cast<float>();
  }
  Eigen::Vector3d toEnu(const Eigen::Vector3f& normalised) const {
    return min + normalised.cast<double>().cwiseProduct(extent());
  }
  // The ray enu(t) = origin + t * direction, t in metres, clipped to the box: [t_near, t_far]
  // (t_near >= 0), or false when it misses.
  bool clip(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double& t_near, double& t_far) const;

  // From the scene's dense cloud (or, without one, the back-projected MVS depth of the views, or
  // without either the SfM points seen from three photos at least).
  static SceneBox fromScene(const Scene& scene);
  nlohmann::json toJson() const;
  static SceneBox fromJson(const nlohmann::json& json);
};

}  // namespace aerial_lift
