// The fused narrow product against Eigen's, for every row panel, column remainder and output.

#include <gtest/gtest.h>

#include <random>

#include "aerial_lift/field/narrow_product.h"

namespace aerial_lift {
namespace {

TEST(NarrowProduct, MatchesEigenForEveryShapeAndOutput) {
  std::mt19937 random(3);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  auto randomMatrix = [&](int rows, int cols) {
    Eigen::MatrixXf m(rows, cols);
    for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = unit(random);
    return m;
  };
  int checked = 0;
  for (int rows : {3, 8, 16, 24, 40, 64, 72})
    for (int depth : {1, 5, 32})
      for (int count : {1, 2, 3, 4, 7, 9})
        for (NarrowOutput output : {NarrowOutput::kLinear, NarrowOutput::kRelu, NarrowOutput::kMaskedByPositive}) {
          const Eigen::MatrixXf a = randomMatrix(rows, depth), x = randomMatrix(depth, count);
          const Eigen::MatrixXf mask = randomMatrix(rows, count);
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

}  // namespace
}  // namespace aerial_lift
