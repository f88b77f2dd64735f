#include "aerial_lift/field/mlp.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <random>

namespace aerial_lift {
namespace {
constexpr Eigen::Index kBlock = 2048;  // samples per parallel block

template <typename Body>
void forEachBlock(Eigen::Index n, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, kBlock), [&](const auto& range) {
    for (Eigen::Index begin = range.begin(); begin < range.end(); begin += kBlock)
      body(begin, std::min(kBlock, range.end() - begin));
  });
}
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
  forEachBlock(n, [&](Eigen::Index begin, Eigen::Index count) {
    Eigen::MatrixXf current, next;
    for (int layer = 0; layer < layerCount(); ++layer) {
      if (layer == 0)
        next.noalias() = weights(layer) * input.middleCols(begin, count);
      else
        next.noalias() = weights(layer) * current;
      if (layer == layerCount() - 1) break;
      next = next.cwiseMax(0.0f);
      if (cache) cache->hidden[layer].middleCols(begin, count) = next;
      current.swap(next);
    }
    output.middleCols(begin, count) = next;
  });
}

void Mlp::backward(const Eigen::MatrixXf& input, const Cache& cache, const Eigen::MatrixXf& output_gradient,
                   std::vector<float>& weight_gradient, Eigen::MatrixXf* input_gradient) const {
  const Eigen::Index n = input.cols();
  if (input_gradient) input_gradient->resize(config_.inputs, n);
  tbb::enumerable_thread_specific<std::vector<float>> local(
      [&] { return std::vector<float>(parameters_.size(), 0.0f); });
  forEachBlock(n, [&](Eigen::Index begin, Eigen::Index count) {
    std::vector<float>& gradient = local.local();
    Eigen::MatrixXf delta = output_gradient.middleCols(begin, count), previous;
    for (int layer = layerCount() - 1; layer >= 0; --layer) {
      Eigen::Map<Eigen::MatrixXf> dw(gradient.data() + offsets_[layer], layerOutputs(layer), layerInputs(layer));
      if (layer == 0)
        dw.noalias() += delta * input.middleCols(begin, count).transpose();
      else
        dw.noalias() += delta * cache.hidden[layer - 1].middleCols(begin, count).transpose();
      if (layer == 0 && !input_gradient) break;
      previous.noalias() = weights(layer).transpose() * delta;
      if (layer > 0) {
        const auto activation = cache.hidden[layer - 1].middleCols(begin, count);
        previous = (activation.array() > 0.0f).select(previous, 0.0f);
      }
      delta.swap(previous);
    }
    if (input_gradient) input_gradient->middleCols(begin, count) = delta;
  });
  for (const auto& g : local)
    for (std::size_t k = 0; k < g.size(); ++k) weight_gradient[k] += g[k];
}

}  // namespace aerial_lift
