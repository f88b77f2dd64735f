// The fused narrow product and the weight-gradient outer products against Eigen's, for every row
// panel, column remainder and output.

#include <gtest/gtest.h>

#include <random>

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
  for (int rows : {3, 8, 16, 24, 40, 64, 72})
    for (int depth : {1, 5, 32})
      for (int count : {1, 2, 3, 4, 7, 9})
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
  EXPECT_EQ(checked, 7 * 3 * 6 * 3);
}

TEST(NarrowProduct, OuterProductsAddUpToEigensWeightGradient) {
  std::mt19937 random(5);
  int checked = 0;
  // Row panels of 24/16/8 and a fallback (3, 5), column groups of 4 with every remainder, chunks
  // of the batch with a remainder.
  for (int rows : {3, 5, 8, 16, 24, 40, 64})
    for (int depth : {1, 2, 3, 4, 7, 40, 64})
      for (int count : {1, 5, 33, 300}) {
        const Eigen::MatrixXf d = randomMatrix(random, rows, count), x = randomMatrix(random, depth, count);
        const Eigen::MatrixXf start = randomMatrix(random, rows, depth);
        const Eigen::MatrixXf expected = start + d * x.transpose();
        Eigen::MatrixXf w = start;
        accumulateOuterProducts(d.data(), rows, x.data(), depth, count, w.data());
        ASSERT_LT((w - expected).cwiseAbs().maxCoeff(), 1e-3f) << rows << "x" << depth << " over " << count;
        ++checked;
      }
  EXPECT_EQ(checked, 7 * 7 * 4);
}

}  // namespace
}  // namespace aerial_lift
