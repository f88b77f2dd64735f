#include "aerial_lift/field/adam.h"

#include <tbb/parallel_for.h>

#include <cmath>

namespace aerial_lift {

Adam::Adam(const AdamConfig& config, std::size_t parameter_count)
    : config_(config), m_(parameter_count, 0.0f), v_(parameter_count, 0.0f) {}

inline void Adam::update(float* parameter, float gradient, std::size_t k, float step_size) {
  m_[k] = config_.beta1 * m_[k] + (1 - config_.beta1) * gradient;
  v_[k] = config_.beta2 * v_[k] + (1 - config_.beta2) * gradient * gradient;
  *parameter -= step_size * m_[k] / (std::sqrt(v_[k] / bias2_) + config_.epsilon);
}

void Adam::step(std::vector<float>& parameters, const std::vector<float>& gradient, float learning_rate) {
  ++steps_;
  const float bias1 = 1 - std::pow(config_.beta1, float(steps_));
  bias2_ = 1 - std::pow(config_.beta2, float(steps_));
  const float step_size = learning_rate / bias1;
  for (std::size_t k = 0; k < parameters.size(); ++k) update(&parameters[k], gradient[k], k, step_size);
}

void Adam::step(std::vector<float>& parameters, const SparseGridGradient& gradient, float learning_rate) {
  ++steps_;
  const float bias1 = 1 - std::pow(config_.beta1, float(steps_));
  bias2_ = 1 - std::pow(config_.beta2, float(steps_));
  const float step_size = learning_rate / bias1;
  const int features = gradient.features();
  const auto& values = gradient.values();
  tbb::parallel_for(0, gradient.levels(), [&](int level) {
    gradient.forEachTouched(level, [&](std::uint32_t entry) {
      for (int f = 0; f < features; ++f) {
        const std::size_t k = std::size_t(entry) * features + f;
        update(&parameters[k], values[k], k, step_size);
      }
    });
  });
}

}  // namespace aerial_lift
