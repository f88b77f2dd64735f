// Adam: the first step moves every parameter by the learning rate against its gradient's sign
// (bias-corrected moments), on the vectorised runs and the short ones alike; the sparse step is the
// dense one on the entries a batch touched, leaves the others as they were, and clears the gradient.

#include <gtest/gtest.h>

#include <random>

#include "aerial_lift/field/adam.h"
#include "aerial_lift/field/hash_grid.h"

namespace aerial_lift {
namespace {

TEST(Adam, FirstStepMovesEachParameterByTheLearningRate) {
  for (std::size_t size : {5, 40}) {  // one short run, one vectorised
    std::vector<float> parameters(size, 1.0f), gradient(size);
    for (std::size_t k = 0; k < size; ++k) gradient[k] = (k % 3 == 0 ? -1.0f : 0.5f) * float(k + 1);
    Adam adam({}, size);
    adam.step(parameters, gradient, 0.01f);
    for (std::size_t k = 0; k < size; ++k)
      EXPECT_NEAR(parameters[k], gradient[k] > 0 ? 0.99f : 1.01f, 1e-6f) << "parameter " << k << " of " << size;
  }
}

TEST(Adam, SparseStepIsTheDenseStepOnTheTouchedEntriesOnly) {
  HashGridConfig config;
  config.levels = 4;
  config.log2_table_size = 9;
  config.coarsest_resolution = 2;
  config.finest_resolution = 40;
  const HashGridEncoding grid(config, {4.0, 2.0, 1.0}, 3);
  std::mt19937 random(8);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  auto scatter = [&](int samples, SparseGridGradient& gradient) {
    std::vector<float> positions(3 * samples), dy(grid.outputDims() * samples);
    for (float& p : positions) p = unit(random);
    for (float& g : dy) g = unit(random) - 0.5f;
    grid.backward(positions.data(), samples, dy.data(), gradient);
  };
  std::vector<float> sparse = grid.parameters(), dense = grid.parameters();
  Adam sparse_adam({}, sparse.size()), dense_adam({}, dense.size());
  SparseGridGradient gradient = grid.makeGradient();
  scatter(30, gradient);
  std::vector<char> touched(sparse.size(), 0);
  for (int level = 0; level < config.levels; ++level)
    gradient.forEachTouched(level, [&](std::uint32_t entry) {
      for (int f = 0; f < config.features_per_level; ++f) touched[std::size_t(entry) * config.features_per_level + f] = 1;
    });
  const std::vector<float> values = gradient.values();
  sparse_adam.step(sparse, gradient, 0.01f);
  dense_adam.step(dense, values, 0.01f);
  for (std::size_t k = 0; k < sparse.size(); ++k) ASSERT_FLOAT_EQ(sparse[k], dense[k]) << "parameter " << k;
  EXPECT_EQ(gradient.touchedCount(), 0u);
  for (float v : gradient.values()) ASSERT_EQ(v, 0.0f);
  // A second batch elsewhere: what only the first touched keeps its value (no step on old moments).
  scatter(3, gradient);
  std::vector<char> touched_again(sparse.size(), 0);
  for (int level = 0; level < config.levels; ++level)
    gradient.forEachTouched(level, [&](std::uint32_t entry) {
      for (int f = 0; f < config.features_per_level; ++f) touched_again[std::size_t(entry) * config.features_per_level + f] = 1;
    });
  const std::vector<float> before = sparse;
  sparse_adam.step(sparse, gradient, 0.01f);
  int kept = 0, moved = 0;
  for (std::size_t k = 0; k < sparse.size(); ++k) {
    if (touched[k] && !touched_again[k]) {
      ASSERT_EQ(sparse[k], before[k]) << "parameter " << k;
      ++kept;
    }
    if (touched_again[k]) moved += sparse[k] != before[k];
  }
  EXPECT_GT(kept, 10);
  EXPECT_GT(moved, 10);
}

}  // namespace
}  // namespace aerial_lift
