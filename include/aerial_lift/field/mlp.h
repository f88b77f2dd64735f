#pragma once
// A small fully connected network as tiny-cuda-nn builds them: no biases, ReLU between layers,
// linear output (the caller applies its output activation). Batches are Eigen column-major
// matrices (one column per sample); forward and backward split the batch into column blocks run in
// parallel (TBB). Each layer of a block is a narrow product with its activation fused
// (narrow_product.h), and so is each layer's weight gradient, a long sum over the block's samples.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace aerial_lift {

struct MlpConfig {
  int inputs = 32;
  int hidden = 64;
  int hidden_layers = 1;
  int outputs = 16;
};

class Mlp {
 public:
  // Post-activation outputs of the hidden layers of one batch, kept for the backward pass.
  struct Cache {
    std::vector<Eigen::MatrixXf> hidden;
  };

  Mlp(const MlpConfig& config, std::uint64_t seed);

  const MlpConfig& config() const { return config_; }
  std::vector<float>& parameters() { return parameters_; }
  const std::vector<float>& parameters() const { return parameters_; }
  std::size_t parameterCount() const { return parameters_.size(); }

  // input: inputs x n; output: outputs x n. With a cache, keeps what backward() needs.
  void forward(const Eigen::MatrixXf& input, Eigen::MatrixXf& output, Cache* cache) const;
  // Accumulates d(loss)/d(weights) into weight_gradient (parameterCount() floats) and, when asked,
  // writes d(loss)/d(input) (inputs x n).
  void backward(const Eigen::MatrixXf& input, const Cache& cache, const Eigen::MatrixXf& output_gradient,
                std::vector<float>& weight_gradient, Eigen::MatrixXf* input_gradient) const;

 private:
  int layerCount() const { return config_.hidden_layers + 1; }
  int layerInputs(int layer) const { return layer == 0 ? config_.inputs : config_.hidden; }
  int layerOutputs(int layer) const { return layer == layerCount() - 1 ? config_.outputs : config_.hidden; }
  Eigen::Map<const Eigen::MatrixXf> weights(int layer) const;

  MlpConfig config_;
  std::vector<float> parameters_;
  std::vector<std::size_t> offsets_;
};

}  // namespace aerial_lift
