#include "aerial_lift/field/label_field.h"

#include <nlohmann/json.hpp>

namespace aerial_lift {

nlohmann::json LabelFieldConfig::toJson() const {
  return {{"encoding", grid.toJson()},
          {"network", {{"n_neurons", hidden}, {"n_hidden_layers", hidden_layers}, {"n_output_dims", outputs}}}};
}

LabelFieldConfig LabelFieldConfig::fromJson(const nlohmann::json& json) {
  LabelFieldConfig config;
  config.grid = HashGridConfig::fromJson(json.at("encoding"), config.grid);
  const auto& n = json.at("network");
  config.hidden = n.value("n_neurons", config.hidden);
  config.hidden_layers = n.value("n_hidden_layers", config.hidden_layers);
  config.outputs = n.value("n_output_dims", config.outputs);
  return config;
}

LabelField::LabelField(const LabelFieldConfig& config, int geometry_features, const Eigen::Vector3d& box_extent,
                       std::uint64_t seed)
    : config_(config),
      geometry_features_(geometry_features),
      grid_(config.grid, box_extent, seed),
      network_({geometry_features + config.grid.levels * config.grid.features_per_level, config.hidden,
                config.hidden_layers, config.outputs},
               seed + 1) {}

void LabelField::forward(const float* positions, const Eigen::MatrixXf& geometry, Eigen::MatrixXf& input,
                         Eigen::MatrixXf& output, Mlp::Cache* cache) const {
  const Eigen::Index n = geometry.cols();
  input.resize(geometry_features_ + grid_.outputDims(), n);
  input.topRows(geometry_features_) = geometry;
  grid_.forward(positions, static_cast<std::size_t>(n), input.data() + geometry_features_,
                static_cast<std::size_t>(input.rows()));
  network_.forward(input, output, cache);
}

void LabelField::backward(const float* positions, const Eigen::MatrixXf& input, const Mlp::Cache& cache,
                          const Eigen::MatrixXf& output_gradient, std::vector<float>& network_gradient,
                          SparseGridGradient& grid_gradient) const {
  Eigen::MatrixXf d_input;
  network_.backward(input, cache, output_gradient, network_gradient, &d_input);
  grid_.backward(positions, static_cast<std::size_t>(input.cols()), d_input.data() + geometry_features_,
                 static_cast<std::size_t>(d_input.rows()), grid_gradient);
}

}  // namespace aerial_lift
