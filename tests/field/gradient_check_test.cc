// Every analytic gradient of the field against central finite differences.

#include <gtest/gtest.h>

#include <random>

#include "aerial_lift/field/hash_grid.h"
#include "aerial_lift/field/mlp.h"
#include "aerial_lift/field/volume_rendering.h"

namespace aerial_lift {
namespace {

// Loss = sum(c .* f(x)) with fixed random c, so d(loss)/d(f) = c.
TEST(GradientCheck, HashGridParameters) {
  HashGridConfig config;
  config.levels = 4;
  config.log2_table_size = 8;  // small table: the fine levels are hashed
  config.coarsest_resolution = 2;
  config.finest_resolution = 16;
  HashGridEncoding grid(config, {3.0, 2.0, 1.0}, 5);
  ASSERT_FALSE(grid.hashed(0));
  ASSERT_TRUE(grid.hashed(3));
  std::mt19937 random(1);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float& p : grid.parameters()) p = unit(random) - 0.5f;
  const int n = 21;  // two batches of eight (the vectorised path) and a scalar tail
  std::vector<float> positions(3 * n);
  for (float& p : positions) p = unit(random);
  std::vector<float> c(grid.outputDims() * n);
  for (float& v : c) v = unit(random) - 0.5f;
  auto loss = [&] {
    std::vector<float> features(grid.outputDims() * n);
    grid.forward(positions.data(), n, features.data());
    double l = 0;
    for (std::size_t k = 0; k < features.size(); ++k) l += double(c[k]) * features[k];
    return l;
  };
  SparseGridGradient gradient = grid.makeGradient();
  grid.backward(positions.data(), n, c.data(), gradient);
  int checked = 0;
  std::vector<std::pair<int, std::uint32_t>> touched;
  for (int level = 0; level < config.levels; ++level)
    gradient.forEachTouched(level, [&](std::uint32_t entry) { touched.emplace_back(level, entry); });
  EXPECT_EQ(touched.size(), gradient.touchedCount());
  for (const auto& [level, entry] : touched)
      for (int f = 0; f < config.features_per_level; ++f) {
        const std::size_t k = std::size_t(entry) * config.features_per_level + f;
        const float saved = grid.parameters()[k];
        grid.parameters()[k] = saved + 1e-2f;
        const double plus = loss();
        grid.parameters()[k] = saved - 1e-2f;
        const double minus = loss();
        grid.parameters()[k] = saved;
        EXPECT_NEAR(gradient.values()[k], (plus - minus) / 2e-2, 1e-4) << "level " << level << " entry " << entry;
        ++checked;
      }
  EXPECT_GT(checked, 100);
  // The optimiser's pass: runs of consecutive touched entries, the same entries, then all cleared.
  std::vector<std::pair<int, std::uint32_t>> consumed;
  for (int level = 0; level < config.levels; ++level)
    gradient.consumeTouched(level, [&](std::uint32_t first, std::uint32_t count, const float*) {
      for (std::uint32_t e = first; e < first + count; ++e) consumed.emplace_back(level, e);
    });
  EXPECT_EQ(consumed, touched);
  EXPECT_EQ(gradient.touchedCount(), 0u);
  for (float v : gradient.values()) ASSERT_EQ(v, 0.0f);
}

// Six levels over a flat box, the finer ones hashed into a small table.
HashGridConfig smallHashedGrid() {
  HashGridConfig config;
  config.levels = 6;
  config.log2_table_size = 10;
  config.coarsest_resolution = 3;
  config.finest_resolution = 90;
  return config;
}

// Batches take the vectorised path, single samples the scalar one: both must agree.
TEST(HashGrid, BatchedAndSingleSampleEncodingsAgree) {
  const HashGridConfig config = smallHashedGrid();
  HashGridEncoding grid(config, {5.0, 3.0, 1.0}, 9);
  std::mt19937 random(4);
  std::uniform_real_distribution<float> unit(-0.1f, 1.1f);  // some outside the box: clamped
  for (float& p : grid.parameters()) p = unit(random);
  const int n = 37, dims = grid.outputDims();
  std::vector<float> positions(3 * n), batch(dims * n), single(dims);
  for (float& p : positions) p = unit(random);
  grid.forward(positions.data(), n, batch.data());
  for (int i = 0; i < n; ++i) {
    grid.forward(positions.data() + 3 * i, 1, single.data());
    for (int d = 0; d < dims; ++d) EXPECT_NEAR(batch[dims * i + d], single[d], 1e-5f) << "sample " << i << " dim " << d;
  }
}

// The batched backward pass (vectorised, prefetching) scatters what one sample at a time does,
// and samples without a gradient touch no entry.
TEST(HashGrid, BatchedAndSingleSampleGradientsAgree) {
  const HashGridConfig config = smallHashedGrid();
  HashGridEncoding grid(config, {5.0, 3.0, 1.0}, 9);
  std::mt19937 random(6);
  std::uniform_real_distribution<float> unit(-0.1f, 1.1f);
  const int n = 45, dims = grid.outputDims();
  std::vector<float> positions(3 * n), dy(dims * n);
  for (float& p : positions) p = unit(random);
  for (float& g : dy) g = unit(random) - 0.5f;
  for (int i : {3, 17, 40})
    for (int d = 0; d < dims; ++d) dy[dims * i + d] = 0.0f;
  SparseGridGradient batch = grid.makeGradient(), single = grid.makeGradient();
  grid.backward(positions.data(), n, dy.data(), batch);
  for (int i = 0; i < n; ++i) grid.backward(positions.data() + 3 * i, 1, dy.data() + dims * i, single);
  ASSERT_EQ(batch.touchedCount(), single.touchedCount());
  for (int level = 0; level < config.levels; ++level) {
    std::vector<std::uint32_t> a, b;
    batch.forEachTouched(level, [&](std::uint32_t e) { a.push_back(e); });
    single.forEachTouched(level, [&](std::uint32_t e) { b.push_back(e); });
    EXPECT_EQ(a, b) << "level " << level;
  }
  for (std::size_t k = 0; k < batch.values().size(); ++k)
    ASSERT_NEAR(batch.values()[k], single.values()[k], 1e-5f) << "parameter " << k;
}

// Into and out of the encoding's rows of a larger matrix (a network input with other rows above):
// the same values and gradients as the contiguous layout, and the other rows left as they were.
TEST(HashGrid, ColumnStrideReadsAndWritesOnlyTheEncodingsRows) {
  const HashGridConfig config = smallHashedGrid();
  HashGridEncoding grid(config, {5.0, 3.0, 1.0}, 9);
  std::mt19937 random(8);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float& p : grid.parameters()) p = unit(random) - 0.5f;
  const int n = 29, dims = grid.outputDims(), above = 5, stride = above + dims;
  std::vector<float> positions(3 * n), contiguous(dims * n), dy(dims * n);
  for (float& p : positions) p = unit(random);
  for (float& g : dy) g = unit(random) - 0.5f;
  grid.forward(positions.data(), n, contiguous.data());
  std::vector<float> strided(stride * n, -7.0f), strided_dy(stride * n, 123.0f);
  grid.forward(positions.data(), n, strided.data() + above, stride);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < above; ++d) ASSERT_EQ(strided[stride * i + d], -7.0f);
    for (int d = 0; d < dims; ++d) {
      ASSERT_EQ(strided[stride * i + above + d], contiguous[dims * i + d]) << "sample " << i << " dim " << d;
      strided_dy[stride * i + above + d] = dy[dims * i + d];
    }
  }
  SparseGridGradient expected = grid.makeGradient(), got = grid.makeGradient();
  grid.backward(positions.data(), n, dy.data(), expected);
  grid.backward(positions.data(), n, strided_dy.data() + above, stride, got);
  EXPECT_EQ(got.touchedCount(), expected.touchedCount());
  EXPECT_EQ(got.values(), expected.values());
}

TEST(GradientCheck, MlpWeightsAndInputs) {
  Mlp mlp({5, 8, 2, 3}, 3);
  std::mt19937 random(2);
  std::normal_distribution<float> normal;
  const int n = 9;
  Eigen::MatrixXf input(5, n), c(3, n);
  for (int i = 0; i < input.size(); ++i) input.data()[i] = normal(random);
  for (int i = 0; i < c.size(); ++i) c.data()[i] = normal(random);
  auto loss = [&](const Eigen::MatrixXf& x) {
    Eigen::MatrixXf out;
    mlp.forward(x, out, nullptr);
    return double((out.array() * c.array()).sum());
  };
  Mlp::Cache cache;
  Eigen::MatrixXf out, d_input;
  mlp.forward(input, out, &cache);
  std::vector<float> d_weights(mlp.parameterCount(), 0.0f);
  mlp.backward(input, cache, c, d_weights, &d_input);
  const float h = 1e-3f;
  for (std::size_t k = 0; k < mlp.parameterCount(); ++k) {
    const float saved = mlp.parameters()[k];
    mlp.parameters()[k] = saved + h;
    const double plus = loss(input);
    mlp.parameters()[k] = saved - h;
    const double minus = loss(input);
    mlp.parameters()[k] = saved;
    EXPECT_NEAR(d_weights[k], (plus - minus) / (2 * h), 2e-3) << "weight " << k;
  }
  for (int k = 0; k < input.size(); ++k) {
    Eigen::MatrixXf shifted = input;
    shifted.data()[k] += h;
    const double plus = loss(shifted);
    shifted.data()[k] -= 2 * h;
    const double minus = loss(shifted);
    EXPECT_NEAR(d_input.data()[k], (plus - minus) / (2 * h), 2e-3) << "input " << k;
  }
}

TEST(GradientCheck, VolumeRenderingDensitiesAndColours) {
  const int n = 6;
  std::vector<float> sigma{0.1f, 0.5f, 2.0f, 0.3f, 1.5f, 0.05f}, delta{0.5f, 0.4f, 0.6f, 0.5f, 0.3f, 0.7f};
  std::vector<float> t(n), rgb(3 * n);
  float acc = 10.0f;
  for (int i = 0; i < n; ++i) t[i] = acc += delta[i];
  for (int i = 0; i < 3 * n; ++i) rgb[i] = 0.1f + 0.13f * i - 0.5f * (i > 8);
  const Eigen::Vector3f background(0.2f, 0.4f, 0.9f), g_rgb(0.3f, -0.7f, 0.5f);
  const float t_far = 20.0f, g_depth = 0.25f;
  auto loss = [&] {
    const RenderedRay r = renderRay(n, sigma.data(), rgb.data(), t.data(), delta.data(), background, t_far);
    return double(g_rgb.dot(r.rgb) + g_depth * r.depth);
  };
  const RenderedRay rendered = renderRay(n, sigma.data(), rgb.data(), t.data(), delta.data(), background, t_far);
  std::vector<float> d_sigma(n), d_rgb(3 * n);
  const Eigen::Vector3f d_background = renderRayBackward(n, sigma.data(), rgb.data(), t.data(), delta.data(),
                                                         rendered, g_rgb, g_depth, d_sigma.data(), d_rgb.data());
  const float h = 1e-3f;
  for (int i = 0; i < n; ++i) {
    const float saved = sigma[i];
    sigma[i] = saved + h;
    const double plus = loss();
    sigma[i] = saved - h;
    const double minus = loss();
    sigma[i] = saved;
    EXPECT_NEAR(d_sigma[i], (plus - minus) / (2 * h), 1e-3) << "sigma " << i;
  }
  for (int i = 0; i < 3 * n; ++i) {
    const float saved = rgb[i];
    rgb[i] = saved + h;
    const double plus = loss();
    rgb[i] = saved - h;
    const double minus = loss();
    rgb[i] = saved;
    EXPECT_NEAR(d_rgb[i], (plus - minus) / (2 * h), 1e-3) << "rgb " << i;
  }
  float transmittance = 1.0f;
  for (int i = 0; i < n; ++i) transmittance *= std::exp(-sigma[i] * delta[i]);
  EXPECT_TRUE(d_background.isApprox(transmittance * g_rgb, 1e-4f));
}

TEST(VolumeRendering, EarlyTerminationAndWeights) {
  std::vector<float> sigma{0.0f, 100.0f, 1.0f, 1.0f}, delta{1.0f, 1.0f, 1.0f, 1.0f};
  EXPECT_EQ(liveSampleCount(4, sigma.data(), delta.data()), 2u);
  // The opaque second sample takes all the weight: the colour is its own, the depth its t.
  const std::vector<float> rgb{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1}, t{1, 2, 3, 4};
  const RenderedRay ray = renderRay(4, sigma.data(), rgb.data(), t.data(), delta.data(), Eigen::Vector3f(1, 1, 1), 10.0f);
  EXPECT_NEAR(ray.rgb.x(), 0.0f, 1e-6);
  EXPECT_NEAR(ray.rgb.y(), 1.0f, 1e-6);
  EXPECT_NEAR(ray.depth, 2.0f, 1e-5);
  EXPECT_NEAR(ray.opacity, 1.0f, 1e-6);
}

}  // namespace
}  // namespace aerial_lift
