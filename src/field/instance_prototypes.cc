#include "aerial_lift/field/instance_prototypes.h"

#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "aerial_lift/cluster/centroids.h"
#include "aerial_lift/core/error.h"

namespace aerial_lift {

InstancePrototypes InstancePrototypes::fromClusters(const PointsRef& outputs,
                                                    const std::vector<Eigen::Vector2d>& surface_xy,
                                                    const std::vector<int>& labels, double margin_m) {
  if (surface_xy.size() != labels.size() || static_cast<std::size_t>(outputs.rows()) != labels.size())
    throw Error("instance prototypes: " + std::to_string(outputs.rows()) + " outputs, " +
                std::to_string(surface_xy.size()) + " surface points and " + std::to_string(labels.size()) +
                " labels");
  InstancePrototypes prototypes;
  prototypes.centroids_ = computeCentroids(outputs, labels).transpose();
  prototypes.extents_.resize(static_cast<std::size_t>(prototypes.centroids_.cols()));
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] >= 0) prototypes.extents_[static_cast<std::size_t>(labels[i])].extend(surface_xy[i]);
  for (Eigen::AlignedBox2d& extent : prototypes.extents_) {
    extent.min().array() -= margin_m;
    extent.max().array() += margin_m;
  }
  return prototypes;
}

std::uint32_t InstancePrototypes::id(const float* output, const Eigen::Vector2d& xy) const {
  const Eigen::Map<const Eigen::VectorXf> value(output, centroids_.rows());
  std::uint32_t best = 0;
  float best_distance = std::numeric_limits<float>::infinity();
  for (std::size_t c = 0; c < extents_.size(); ++c) {
    if (!extents_[c].contains(xy)) continue;
    const float distance = (centroids_.col(static_cast<Eigen::Index>(c)) - value).squaredNorm();
    if (distance < best_distance) best_distance = distance, best = static_cast<std::uint32_t>(c + 1);
  }
  return best;
}

nlohmann::json InstancePrototypes::toJson() const {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t c = 0; c < extents_.size(); ++c) {
    const auto centroid = centroids_.col(static_cast<Eigen::Index>(c));
    const Eigen::AlignedBox2d& e = extents_[c];
    out.push_back({{"centroid", std::vector<float>(centroid.data(), centroid.data() + centroid.size())},
                   {"extent_m", {e.min().x(), e.min().y(), e.max().x(), e.max().y()}}});
  }
  return out;
}

InstancePrototypes InstancePrototypes::fromJson(const nlohmann::json& json, int dimensions) {
  if (!json.is_array()) throw Error("instance prototypes: expected an array");
  InstancePrototypes prototypes;
  prototypes.centroids_.resize(dimensions, static_cast<Eigen::Index>(json.size()));
  for (std::size_t c = 0; c < json.size(); ++c) {
    std::vector<float> centroid;
    std::vector<double> extent;
    try {
      centroid = json[c].at("centroid").get<std::vector<float>>();
      extent = json[c].at("extent_m").get<std::vector<double>>();
    } catch (const nlohmann::json::exception& e) {
      throw Error("instance prototypes: prototype " + std::to_string(c) + ": " + e.what());
    }
    if (static_cast<int>(centroid.size()) != dimensions || extent.size() != 4)
      throw Error("instance prototypes: prototype " + std::to_string(c) + " has a centroid of " +
                  std::to_string(centroid.size()) + " values (expected " + std::to_string(dimensions) +
                  ") or an extent of " + std::to_string(extent.size()) + " (expected 4)");
    prototypes.centroids_.col(static_cast<Eigen::Index>(c)) = Eigen::Map<const Eigen::VectorXf>(centroid.data(), dimensions);
    prototypes.extents_.emplace_back(Eigen::Vector2d(extent[0], extent[1]), Eigen::Vector2d(extent[2], extent[3]));
  }
  return prototypes;
}

}  // namespace aerial_lift
