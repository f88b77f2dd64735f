// The fused narrow product and the weight-gradient outer products against Eigen's, for every row
// panel (AVX2's 8/16/24, AVX-512's 16-64 and its masked half panel), column remainder and output;
// and the tiles' sums to the bit against one FMA per term in order, so that the AVX2 and the
// AVX-512 builds train the fields to the same bits.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "aerial_lift/field/narrow_product.h"

namespace aerial_lift {
namespace {

Eigen::MatrixXf randomMatrix(std::mt19937& random, int rows, int cols) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Eigen::MatrixXf m(rows, cols);
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = unit(random);
  return m;
}

TEST(NarrowProduct, MatchesEigenForEveryShapeAndOutput) {
  std::mt19937 random(3);
  int checked = 0;
  // Tiled rows (multiples of 8, up to several 64-row tiles) and Eigen's (the others).
  const std::vector<int> row_counts = {3, 5, 8, 16, 24, 32, 40, 48, 56, 64, 72, 136};
  const std::vector<int> column_counts = {1, 2, 3, 4, 5, 6, 7, 9, 13};
  for (int rows : row_counts)
    for (int depth : {1, 5, 32})
      for (int count : column_counts)
        for (NarrowOutput output : {NarrowOutput::kLinear, NarrowOutput::kRelu, NarrowOutput::kMaskedByPositive}) {
          const Eigen::MatrixXf a = randomMatrix(random, rows, depth), x = randomMatrix(random, depth, count);
          const Eigen::MatrixXf mask = randomMatrix(random, rows, count);
          Eigen::MatrixXf expected = a * x;
          if (output == NarrowOutput::kRelu) expected = expected.cwiseMax(0.0f);
          if (output == NarrowOutput::kMaskedByPositive) expected = (mask.array() > 0.0f).select(expected, 0.0f);
          Eigen::MatrixXf y(rows, count);
          narrowProduct(a.data(), rows, depth, x.data(), count, y.data(), output, mask.data());
          ASSERT_LT((y - expected).cwiseAbs().maxCoeff(), 1e-4f)
              << rows << "x" << depth << " times " << count << " columns, output " << int(output);
          ++checked;
        }
  EXPECT_EQ(checked, int(row_counts.size() * column_counts.size()) * 3 * 3);
}

TEST(NarrowProduct, OuterProductsAddUpToEigensWeightGradient) {
  std::mt19937 random(5);
  int checked = 0;
  // Tiled rows and Eigen's, column groups of 4 (AVX2) and 6 (AVX-512) with every remainder, chunks
  // of the batch with a remainder.
  const std::vector<int> row_counts = {3, 5, 8, 16, 24, 40, 48, 64, 72};
  const std::vector<int> depths = {1, 2, 3, 4, 5, 6, 7, 40, 64};
  for (int rows : row_counts)
    for (int depth : depths)
      for (int count : {1, 5, 33, 300}) {
        const Eigen::MatrixXf d = randomMatrix(random, rows, count), x = randomMatrix(random, depth, count);
        const Eigen::MatrixXf start = randomMatrix(random, rows, depth);
        const Eigen::MatrixXf expected = start + d * x.transpose();
        Eigen::MatrixXf w = start;
        accumulateOuterProducts(d.data(), rows, x.data(), depth, count, w.data());
        ASSERT_LT((w - expected).cwiseAbs().maxCoeff(), 1e-3f) << rows << "x" << depth << " over " << count;
        ++checked;
      }
  EXPECT_EQ(checked, int(row_counts.size() * depths.size()) * 4);
}

TEST(NarrowProduct, TilesSumEveryTermInOrderToTheBit) {
#if !(defined(__AVX2__) && defined(__FMA__))
  GTEST_SKIP() << "a build without AVX2/FMA has no tiles (Eigen's product sums in its own order)";
#endif
  std::mt19937 random(11);
  for (int rows : {8, 24, 40, 64, 136})
    for (int depth : {7, 64})
      for (int count : {5, 300}) {
        const Eigen::MatrixXf a = randomMatrix(random, rows, depth), x = randomMatrix(random, depth, count);
        const Eigen::MatrixXf d = randomMatrix(random, rows, count), start = randomMatrix(random, rows, depth);
        Eigen::MatrixXf y(rows, count), w = start;
        narrowProduct(a.data(), rows, depth, x.data(), count, y.data(), NarrowOutput::kRelu);
        accumulateOuterProducts(d.data(), rows, x.data(), depth, count, w.data());
        for (int i = 0; i < rows; ++i) {
          for (int j = 0; j < count; ++j) {
            float sum = 0.0f;
            for (int k = 0; k < depth; ++k) sum = std::fma(a(i, k), x(k, j), sum);
            ASSERT_EQ(y(i, j), std::max(sum, 0.0f)) << rows << "x" << depth << " at " << i << "," << j;
          }
          for (int k = 0; k < depth; ++k) {
            float sum = start(i, k);
            for (int j = 0; j < count; ++j) sum = std::fma(d(i, j), x(k, j), sum);
            ASSERT_EQ(w(i, k), sum) << rows << "x" << depth << " over " << count << " at " << i << "," << k;
          }
        }
      }
}

}  // namespace
}  // namespace aerial_lift
