#include "aerial_lift/field/radiance_field.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "aerial_lift/core/error.h"
#include "aerial_lift/field/column_blocks.h"
#include "aerial_lift/field/spherical_harmonics.h"

namespace aerial_lift {

nlohmann::json RadianceFieldConfig::toJson() const {
  return {{"encoding", grid.toJson()},
          {"density_network", {{"n_neurons", density_hidden}, {"n_hidden_layers", 1}, {"n_output_dims", geometry_features}}},
          {"colour_network", {{"n_neurons", colour_hidden}, {"n_hidden_layers", colour_hidden_layers}}},
          {"appearance", {{"n_dims", appearance_dims}, {"n_images", appearance_images}}}};
}

RadianceFieldConfig RadianceFieldConfig::fromJson(const nlohmann::json& json) {
  RadianceFieldConfig config;
  config.grid = HashGridConfig::fromJson(json.at("encoding"), config.grid);
  config.density_hidden = json.at("density_network").value("n_neurons", config.density_hidden);
  config.geometry_features = json.at("density_network").value("n_output_dims", config.geometry_features);
  config.colour_hidden = json.at("colour_network").value("n_neurons", config.colour_hidden);
  config.colour_hidden_layers = json.at("colour_network").value("n_hidden_layers", config.colour_hidden_layers);
  // Fields of runs from before the appearance codes have none.
  const nlohmann::json appearance = json.value("appearance", nlohmann::json::object());
  config.appearance_dims = appearance.value("n_dims", 0);
  config.appearance_images = appearance.value("n_images", 0);
  return config;
}

RadianceField::RadianceField(const RadianceFieldConfig& config, const SceneBox& box, std::uint64_t seed)
    : config_(config),
      density_bias_(static_cast<float>(-std::log(box.longestSide()))),
      grid_(config.grid, box.extent(), seed),
      density_({config.grid.levels * config.grid.features_per_level, config.density_hidden, 1, config.geometry_features},
               seed + 1),
      colour_({config.geometry_features + kShValues + config.appearance_dims, config.colour_hidden,
               config.colour_hidden_layers, 3},
              seed + 2),
      appearance_(static_cast<std::size_t>(std::max(0, config.appearance_dims) * std::max(0, config.appearance_images)), 0.0f) {}

Eigen::VectorXf RadianceField::appearanceCode(int image) const {
  const int dims = config_.appearance_dims;
  Eigen::VectorXf code = Eigen::VectorXf::Zero(dims);
  if (dims == 0 || config_.appearance_images == 0) return code;
  if (image >= 0 && image < config_.appearance_images)
    return Eigen::Map<const Eigen::VectorXf>(appearance_.data() + std::size_t(image) * dims, dims);
  for (int k = 0; k < config_.appearance_images; ++k)
    code += Eigen::Map<const Eigen::VectorXf>(appearance_.data() + std::size_t(k) * dims, dims);
  return code / static_cast<float>(config_.appearance_images);
}

int RadianceField::appearanceInputRow() const { return config_.geometry_features + kShValues; }

float RadianceField::density(float raw) const { return std::exp(std::clamp(raw + density_bias_, -15.0f, 15.0f)); }

void RadianceField::evaluateGeometry(const float* positions, std::size_t n, Geometry& out, Mlp::Cache* cache) const {
  out.encoded.resize(grid_.outputDims(), static_cast<Eigen::Index>(n));
  grid_.forward(positions, n, out.encoded.data());
  density_.forward(out.encoded, out.features, cache);
  out.sigma.resize(n);
  forEachColumnBlock(out.features.cols(), kColumnBlock, [&](Eigen::Index begin, Eigen::Index count) {
    for (Eigen::Index i = begin; i < begin + count; ++i) out.sigma[static_cast<std::size_t>(i)] = density(out.features(0, i));
  });
}

void RadianceField::evaluateDensity(const std::vector<float>& positions, std::vector<float>& sigma) const {
  Geometry geometry;
  evaluateGeometry(positions.data(), positions.size() / 3, geometry, nullptr);
  sigma = std::move(geometry.sigma);
}

void RadianceField::evaluateColour(const Eigen::MatrixXf& features, const float* directions,
                                   const Eigen::MatrixXf& appearance, Eigen::MatrixXf& input, Eigen::MatrixXf& rgb,
                                   Mlp::Cache* cache) const {
  const Eigen::Index n = features.cols();
  const int g = config_.geometry_features, a = config_.appearance_dims;
  const bool shared = appearance.cols() == 1;
  if (a > 0 && (appearance.rows() != a || (!shared && appearance.cols() != n)))
    throw Error("evaluateColour: appearance codes of the wrong shape");
  input.resize(g + kShValues + a, n);
  forEachColumnBlock(n, kColumnBlock, [&](Eigen::Index begin, Eigen::Index count) {
    for (Eigen::Index i = begin; i < begin + count; ++i) {
      input.col(i).head(g) = features.col(i);
      sphericalHarmonicsDegree4(directions + 3 * i, input.col(i).data() + g);
      if (a > 0) input.col(i).tail(a) = appearance.col(shared ? 0 : i);
    }
  });
  colour_.forward(input, rgb, cache);
  forEachColumnBlock(n, kColumnBlock, [&](Eigen::Index begin, Eigen::Index count) {
    auto block = rgb.middleCols(begin, count).array();
    block = (1.0f + (-block).exp()).inverse();
  });
}

}  // namespace aerial_lift
