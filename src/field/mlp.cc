#include "aerial_lift/field/mlp.h"

#include "aerial_lift/field/column_blocks.h"
#include "aerial_lift/field/narrow_product.h"

#include <tbb/enumerable_thread_specific.h>

#include <cmath>
#include <random>

namespace aerial_lift {
namespace {
constexpr Eigen::Index kBlock = 2048;  // samples per parallel block: a block's activations stay in L2
}  // namespace

Mlp::Mlp(const MlpConfig& config, std::uint64_t seed) : config_(config) {
  std::mt19937_64 random(seed);
  std::size_t offset = 0;
  for (int layer = 0; layer < layerCount(); ++layer) {
    offsets_.push_back(offset);
    offset += std::size_t(layerInputs(layer)) * layerOutputs(layer);
  }
  offsets_.push_back(offset);
  parameters_.resize(offset);
  for (int layer = 0; layer < layerCount(); ++layer) {
    // He-uniform for layers feeding a ReLU, Xavier-uniform for the linear output.
    const bool last = layer == layerCount() - 1;
    const double fan_in = layerInputs(layer), fan_out = layerOutputs(layer);
    const double bound = last ? std::sqrt(6.0 / (fan_in + fan_out)) : std::sqrt(6.0 / fan_in);
    std::uniform_real_distribution<float> uniform(-bound, bound);
    for (std::size_t k = offsets_[layer]; k < offsets_[layer + 1]; ++k) parameters_[k] = uniform(random);
  }
}

Eigen::Map<const Eigen::MatrixXf> Mlp::weights(int layer) const {
  return {parameters_.data() + offsets_[layer], layerOutputs(layer), layerInputs(layer)};
}

void Mlp::forward(const Eigen::MatrixXf& input, Eigen::MatrixXf& output, Cache* cache) const {
  const Eigen::Index n = input.cols();
  output.resize(config_.outputs, n);
  if (cache) {
    cache->hidden.resize(config_.hidden_layers);
    for (auto& h : cache->hidden) h.resize(config_.hidden, n);
  }
  forEachColumnBlock(n, kBlock, [&](Eigen::Index begin, Eigen::Index count) {
    // Without a cache the hidden activations of the block live in two buffers in turn.
    Eigen::MatrixXf buffers[2];
    const float* current = input.col(begin).data();
    for (int layer = 0; layer < layerCount(); ++layer) {
      const bool last = layer == layerCount() - 1;
      float* next;
      if (last) {
        next = output.col(begin).data();
      } else if (cache) {
        next = cache->hidden[layer].col(begin).data();
      } else {
        buffers[layer % 2].resize(config_.hidden, count);
        next = buffers[layer % 2].data();
      }
      narrowProduct(parameters_.data() + offsets_[layer], layerOutputs(layer), layerInputs(layer), current, count, next,
                    last ? NarrowOutput::kLinear : NarrowOutput::kRelu);
      current = next;
    }
  });
}

void Mlp::backward(const Eigen::MatrixXf& input, const Cache& cache, const Eigen::MatrixXf& output_gradient,
                   std::vector<float>& weight_gradient, Eigen::MatrixXf* input_gradient) const {
  const Eigen::Index n = input.cols();
  if (input_gradient) input_gradient->resize(config_.inputs, n);
  std::vector<Eigen::MatrixXf> transposed(layerCount());
  for (int layer = 0; layer < layerCount(); ++layer) transposed[layer] = weights(layer).transpose();
  tbb::enumerable_thread_specific<std::vector<float>> local(
      [&] { return std::vector<float>(parameters_.size(), 0.0f); });
  forEachColumnBlock(n, kBlock, [&](Eigen::Index begin, Eigen::Index count) {
    std::vector<float>& gradient = local.local();
    Eigen::MatrixXf buffers[2];
    const float* delta = output_gradient.col(begin).data();
    for (int layer = layerCount() - 1; layer >= 0; --layer) {
      const int outputs = layerOutputs(layer), inputs = layerInputs(layer);
      const float* layer_input = layer == 0 ? input.col(begin).data() : cache.hidden[layer - 1].col(begin).data();
      accumulateOuterProducts(delta, outputs, layer_input, inputs, count, gradient.data() + offsets_[layer]);
      if (layer == 0 && !input_gradient) break;
      float* previous;
      if (layer == 0) {
        previous = input_gradient->col(begin).data();
      } else {
        buffers[layer % 2].resize(inputs, count);
        previous = buffers[layer % 2].data();
      }
      // Through the layer, then (below the first layer) through the ReLU of the layer before.
      narrowProduct(transposed[layer].data(), inputs, outputs, delta, count, previous,
                    layer > 0 ? NarrowOutput::kMaskedByPositive : NarrowOutput::kLinear,
                    layer > 0 ? cache.hidden[layer - 1].col(begin).data() : nullptr);
      delta = previous;
    }
  });
  for (const auto& g : local)
    for (std::size_t k = 0; k < g.size(); ++k) weight_gradient[k] += g[k];
}

}  // namespace aerial_lift
