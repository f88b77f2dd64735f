#include "aerial_lift/field/adam.h"

#include <tbb/parallel_for.h>

#include <Eigen/Core>
#include <cmath>

namespace aerial_lift {

Adam::Adam(const AdamConfig& config, std::size_t parameter_count)
    : config_(config), m_(parameter_count, 0.0f), v_(parameter_count, 0.0f) {}

namespace {

// One Adam update of parameters p with moments m, v and gradient g: one scalar each, or Eigen arrays.
template <typename Value, typename Gradient>
void adamUpdate(Value& p, Value& m, Value& v, const Gradient& g, const AdamConfig& config, float step_size,
                float bias2) {
  using std::sqrt;
  m = config.beta1 * m + (1 - config.beta1) * g;
  v = config.beta2 * v + (1 - config.beta2) * g * g;
  p -= step_size * m / (sqrt(v / bias2) + config.epsilon);
}

}  // namespace

// Parameters [first, first + count) with their gradients: vectorised (Eigen arrays) for long
// runs (the MLPs, the dense levels), one by one for the short runs of the hashed levels.
void Adam::update(float* parameters, const float* gradient, std::size_t first, std::size_t count, float step_size) {
  constexpr std::size_t kShortRun = 16;
  if (count < kShortRun) {
    for (std::size_t k = first; k < first + count; ++k)
      adamUpdate(parameters[k], m_[k], v_[k], gradient[k - first], config_, step_size, bias2_);
    return;
  }
  const auto n = static_cast<Eigen::Index>(count);
  Eigen::Map<Eigen::ArrayXf> p(parameters + first, n), m(m_.data() + first, n), v(v_.data() + first, n);
  adamUpdate(p, m, v, Eigen::Map<const Eigen::ArrayXf>(gradient, n), config_, step_size, bias2_);
}

float Adam::beginStep(float learning_rate) {
  ++steps_;
  const float bias1 = 1 - std::pow(config_.beta1, float(steps_));
  bias2_ = 1 - std::pow(config_.beta2, float(steps_));
  return learning_rate / bias1;
}

void Adam::step(std::vector<float>& parameters, const std::vector<float>& gradient, float learning_rate) {
  update(parameters.data(), gradient.data(), 0, parameters.size(), beginStep(learning_rate));
}

void Adam::step(std::vector<float>& parameters, SparseGridGradient& gradient, float learning_rate) {
  const float step_size = beginStep(learning_rate);
  const int features = gradient.features();
  tbb::parallel_for(0, gradient.levels(), [&](int level) {
    gradient.consumeTouched(level, [&](std::uint32_t first, std::uint32_t count, const float* values) {
      update(parameters.data(), values, std::size_t(first) * features, std::size_t(count) * features, step_size);
    });
  });
}

}  // namespace aerial_lift
