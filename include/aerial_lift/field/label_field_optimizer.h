#pragma once
// Adam over a LabelField's grid and network with their gradient buffers, shared by the semantic
// and instance trainers (and saved to and restored from their checkpoints under a name prefix).

#include <string>
#include <vector>

#include "aerial_lift/field/adam.h"
#include "aerial_lift/field/checkpoint.h"
#include "aerial_lift/field/label_field.h"

namespace aerial_lift {

class LabelFieldOptimizer {
 public:
  explicit LabelFieldOptimizer(LabelField& field);

  SparseGridGradient& gridGradient() { return grid_gradient_; }
  std::vector<float>& networkGradient() { return network_gradient_; }
  // Applies and clears the accumulated gradients.
  void step(float learning_rate);

  void save(Checkpoint& checkpoint, const std::string& prefix) const;
  void restore(const Checkpoint& checkpoint, const std::string& prefix);

 private:
  LabelField& field_;
  Adam grid_adam_, network_adam_;
  SparseGridGradient grid_gradient_;
  std::vector<float> network_gradient_;
};

// Exponential decay from `initial` to `final` over `iterations`.
float decayedLearningRate(float initial, float final, int iteration, int iterations);

}  // namespace aerial_lift
