#include "aerial_lift/field/appearance_fitting.h"

#include "aerial_lift/field/adam.h"
#include "aerial_lift/field/weighted_samples.h"

namespace aerial_lift {

Eigen::VectorXf fitAppearanceCode(const TrainedFields& fields, const std::vector<Ray>& rays,
                                  const std::vector<Eigen::Vector3f>& targets, const AppearanceFitOptions& options) {
  const RadianceField& field = *fields.radiance;
  const int dims = field.config().appearance_dims;
  Eigen::VectorXf code = field.appearanceCode(-1);
  if (dims == 0 || rays.empty()) return code;
  // The geometry is frozen: its samples, weights and features are computed once.
  WeightedSamples samples;
  weightedSamples(field, *fields.occupancy, fields.box, fields.marching, rays, options.min_weight, samples);
  const Eigen::Vector3f background = field.backgroundColour();
  std::vector<float> parameters(code.data(), code.data() + dims), gradient(dims, 0.0f);
  Adam adam({}, dims);
  std::vector<float> unused(field.colourNetwork().parameterCount(), 0.0f);
  const float inverse_rays = 1.0f / static_cast<float>(rays.size());
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    const Eigen::MatrixXf shared = Eigen::Map<const Eigen::VectorXf>(parameters.data(), dims);
    Eigen::MatrixXf input, rgb;
    Mlp::Cache cache;
    field.evaluateColour(samples.geometry, samples.directions.data(), shared, input, rgb, &cache);
    Eigen::MatrixXf d_rgb = Eigen::MatrixXf::Zero(3, rgb.cols());
    for (std::size_t r = 0; r < rays.size(); ++r) {
      Eigen::Vector3f pixel = (1.0f - samples.opacity[r]) * background;
      for (std::uint32_t s = samples.ray_begin[r]; s < samples.ray_begin[r + 1]; ++s) pixel += samples.weights[s] * rgb.col(s);
      const Eigen::Vector3f d_pixel = (2.0f / 3.0f) * inverse_rays * (pixel - targets[r]);
      for (std::uint32_t s = samples.ray_begin[r]; s < samples.ray_begin[r + 1]; ++s) d_rgb.col(s) = samples.weights[s] * d_pixel;
    }
    const Eigen::MatrixXf d_logits = (d_rgb.array() * rgb.array() * (1.0f - rgb.array())).matrix();
    Eigen::MatrixXf d_input;
    field.colourNetwork().backward(input, cache, d_logits, unused, &d_input);
    const Eigen::VectorXf d_code = d_input.middleRows(field.appearanceInputRow(), dims).rowwise().sum();
    for (int j = 0; j < dims; ++j) gradient[j] = d_code[j];
    adam.step(parameters, gradient, options.learning_rate);
  }
  return Eigen::Map<const Eigen::VectorXf>(parameters.data(), dims);
}

}  // namespace aerial_lift
