#pragma once
// A label head of the paper's later stages: a small MLP on the frozen geometry features of the
// radiance field concatenated with a light hash grid of its own (so that classes and instances get
// the spatial resolution they need without touching the geometry). The outputs are rendered
// volumetrically with the frozen geometry's weights: class logits for the semantic field,
// embeddings or slot logits for the instance field.

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "aerial_lift/field/hash_grid.h"
#include "aerial_lift/field/mlp.h"

namespace aerial_lift {

struct LabelFieldConfig {
  HashGridConfig grid{12, 2, 17, 16, 1024};
  int hidden = 64;
  int hidden_layers = 1;
  int outputs = 5;

  nlohmann::json toJson() const;
  static LabelFieldConfig fromJson(const nlohmann::json& json);
};

class LabelField {
 public:
  LabelField(const LabelFieldConfig& config, int geometry_features, const Eigen::Vector3d& box_extent,
             std::uint64_t seed);

  const LabelFieldConfig& config() const { return config_; }
  int outputs() const { return config_.outputs; }
  HashGridEncoding& grid() { return grid_; }
  const HashGridEncoding& grid() const { return grid_; }
  Mlp& network() { return network_; }
  const Mlp& network() const { return network_; }

  // positions: 3 x n normalised; geometry: geometry_features x n. Fills input (kept for backward)
  // and output (outputs x n).
  void forward(const float* positions, const Eigen::MatrixXf& geometry, Eigen::MatrixXf& input,
               Eigen::MatrixXf& output, Mlp::Cache* cache) const;
  // Accumulates the network's weight gradient and the grid's sparse gradient.
  void backward(const float* positions, const Eigen::MatrixXf& input, const Mlp::Cache& cache,
                const Eigen::MatrixXf& output_gradient, std::vector<float>& network_gradient,
                SparseGridGradient& grid_gradient) const;

 private:
  LabelFieldConfig config_;
  int geometry_features_;
  HashGridEncoding grid_;
  Mlp network_;
};

}  // namespace aerial_lift
