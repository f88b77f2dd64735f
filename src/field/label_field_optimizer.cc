#include "aerial_lift/field/label_field_optimizer.h"

#include <algorithm>
#include <cmath>

namespace aerial_lift {

LabelFieldOptimizer::LabelFieldOptimizer(LabelField& field)
    : field_(field),
      grid_adam_({}, field.grid().parameterCount()),
      network_adam_({}, field.network().parameterCount()),
      grid_gradient_(field.grid().makeGradient()),
      network_gradient_(field.network().parameterCount(), 0.0f) {}

void LabelFieldOptimizer::step(float learning_rate) {
  grid_adam_.step(field_.grid().parameters(), grid_gradient_, learning_rate);
  network_adam_.step(field_.network().parameters(), network_gradient_, learning_rate);
  std::fill(network_gradient_.begin(), network_gradient_.end(), 0.0f);
}

void LabelFieldOptimizer::save(Checkpoint& checkpoint, const std::string& prefix) const {
  checkpoint.put(prefix + ".grid", field_.grid().parameters());
  checkpoint.put(prefix + ".network", field_.network().parameters());
  checkpoint.put(prefix + ".adam.grid.m", grid_adam_.firstMoment());
  checkpoint.put(prefix + ".adam.grid.v", grid_adam_.secondMoment());
  checkpoint.put(prefix + ".adam.network.m", network_adam_.firstMoment());
  checkpoint.put(prefix + ".adam.network.v", network_adam_.secondMoment());
  checkpoint.meta()["adam_steps"][prefix] = grid_adam_.steps();
}

void LabelFieldOptimizer::restore(const Checkpoint& checkpoint, const std::string& prefix) {
  checkpoint.get(prefix + ".grid", field_.grid().parameters());
  checkpoint.get(prefix + ".network", field_.network().parameters());
  checkpoint.get(prefix + ".adam.grid.m", grid_adam_.firstMoment());
  checkpoint.get(prefix + ".adam.grid.v", grid_adam_.secondMoment());
  checkpoint.get(prefix + ".adam.network.m", network_adam_.firstMoment());
  checkpoint.get(prefix + ".adam.network.v", network_adam_.secondMoment());
  const auto steps = checkpoint.meta().at("adam_steps").at(prefix).get<std::uint64_t>();
  grid_adam_.setSteps(steps);
  network_adam_.setSteps(steps);
}

float decayedLearningRate(float initial, float final, int iteration, int iterations) {
  const double progress = std::min(1.0, double(iteration) / std::max(1, iterations));
  return static_cast<float>(initial * std::pow(double(final) / initial, progress));
}

}  // namespace aerial_lift
