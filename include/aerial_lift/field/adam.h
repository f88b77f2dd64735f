#pragma once
// Adam (Kingma & Ba) with instant-ngp's settings by default (beta 0.9 / 0.99, epsilon 1e-15).
// Dense steps update every parameter (the MLPs); sparse steps update only the hash-grid entries a
// batch touched, keeping the moments of the others as they were (PyTorch's SparseAdam semantics).

#include <cstdint>
#include <vector>

#include "aerial_lift/field/hash_grid.h"

namespace aerial_lift {

struct AdamConfig {
  float beta1 = 0.9f;
  float beta2 = 0.99f;
  float epsilon = 1e-15f;
};

class Adam {
 public:
  Adam(const AdamConfig& config, std::size_t parameter_count);

  void step(std::vector<float>& parameters, const std::vector<float>& gradient, float learning_rate);
  // Updates the entries the gradient touched and clears the gradient.
  void step(std::vector<float>& parameters, SparseGridGradient& gradient, float learning_rate);

  std::uint64_t steps() const { return steps_; }
  // Moments and step count, for checkpoints.
  std::vector<float>& firstMoment() { return m_; }
  std::vector<float>& secondMoment() { return v_; }
  const std::vector<float>& firstMoment() const { return m_; }
  const std::vector<float>& secondMoment() const { return v_; }
  void setSteps(std::uint64_t steps) { steps_ = steps; }

 private:
  // Counts the step and returns its step size (the learning rate over the first moment's bias).
  float beginStep(float learning_rate);
  void update(float* parameters, const float* gradient, std::size_t first, std::size_t count, float step_size);

  AdamConfig config_;
  std::vector<float> m_, v_;
  std::uint64_t steps_ = 0;
  float bias2_ = 1.0f;
};

}  // namespace aerial_lift
