#pragma once
// The buildings a trained instance field tells apart, and how a rendered or queried output becomes
// a building id: the nearest prototype (mean output of a cluster: a Contrastive Lift embedding
// centroid, or a linear-assignment slot's mean probabilities), among the prototypes whose
// horizontal extent holds the surface point. A building is compact, so a prototype may not claim a
// stray pixel across the city; without that gate every blurred output at a roof edge lands on some
// far cluster and becomes a false building of a few pixels.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "aerial_lift/cluster/point_matrix.h"

namespace aerial_lift {

class InstancePrototypes {
 public:
  // One prototype per cluster label 0..max of `labels` (-1 = noise, skipped): the mean output
  // of its members and the box of their surface points (ENU x, y metres) grown by `margin_m`.
  static InstancePrototypes fromClusters(const PointsRef& outputs, const std::vector<Eigen::Vector2d>& surface_xy,
                                         const std::vector<int>& labels, double margin_m);

  // 1-based index of the nearest prototype among the prototypes whose extent holds `xy`; 0 when
  // none does (a building no training view let the field tell apart).
  std::uint32_t id(const float* output, const Eigen::Vector2d& xy) const;

  std::size_t size() const { return extents_.size(); }
  int dimensions() const { return static_cast<int>(centroids_.rows()); }

  nlohmann::json toJson() const;
  // Error when the JSON is malformed or its centroids are not `dimensions` long.
  static InstancePrototypes fromJson(const nlohmann::json& json, int dimensions);

 private:
  Eigen::MatrixXf centroids_;               // one column per prototype
  std::vector<Eigen::AlignedBox2d> extents_;
};

}  // namespace aerial_lift
