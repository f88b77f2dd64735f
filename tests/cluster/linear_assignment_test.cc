#include "aerial_lift/cluster/linear_assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

double costOf(const Eigen::MatrixXd& cost, const std::vector<int>& assignment) {
  double total = 0.0;
  for (size_t row = 0; row < assignment.size(); ++row) {
    if (assignment[row] >= 0) total += cost(static_cast<Eigen::Index>(row), assignment[row]);
  }
  return total;
}

// min(rows, cols) distinct columns, one per assigned row.
void expectValidAssignment(const Eigen::MatrixXd& cost, const std::vector<int>& assignment) {
  ASSERT_EQ(static_cast<Eigen::Index>(assignment.size()), cost.rows());
  std::vector<char> used(cost.cols(), 0);
  int assigned = 0;
  for (const int column : assignment) {
    if (column < 0) continue;
    ASSERT_LT(column, cost.cols());
    EXPECT_FALSE(used[column]) << "column " << column << " used twice";
    used[column] = 1;
    ++assigned;
  }
  EXPECT_EQ(assigned, std::min(cost.rows(), cost.cols()));
}

// The cheapest assignment over all permutations of the larger side.
double bruteForceMinimum(const Eigen::MatrixXd& cost) {
  const bool transpose = cost.rows() > cost.cols();
  const Eigen::MatrixXd wide = transpose ? Eigen::MatrixXd(cost.transpose()) : cost;
  std::vector<int> columns(wide.cols());
  std::iota(columns.begin(), columns.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double total = 0.0;
    for (Eigen::Index row = 0; row < wide.rows(); ++row) total += wide(row, columns[row]);
    best = std::min(best, total);
  } while (std::next_permutation(columns.begin(), columns.end()));
  return best;
}

TEST(LinearAssignment, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> uniform(-5.0, 20.0);
  for (const auto& [rows, cols] : std::vector<std::pair<int, int>>{{5, 5}, {4, 6}, {6, 4}}) {
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::MatrixXd cost(rows, cols);
      for (int i = 0; i < rows; ++i) {
        for (int j = 0; j < cols; ++j) cost(i, j) = uniform(rng);
      }
      const std::vector<int> assignment = solveLinearAssignment(cost);
      expectValidAssignment(cost, assignment);
      EXPECT_NEAR(costOf(cost, assignment), bruteForceMinimum(cost), 1e-9)
          << rows << "x" << cols << " trial " << trial;
    }
  }
}

TEST(LinearAssignment, TextbookExample) {
  // Workers x jobs; the optimum 13 = 2 + 6 + 1 + 4 assigns job 1, 0, 2, 3.
  Eigen::MatrixXd cost(4, 4);
  cost << 9, 2, 7, 8,  //
      6, 4, 3, 7,      //
      5, 8, 1, 8,      //
      7, 6, 9, 4;
  EXPECT_EQ(solveLinearAssignment(cost), (std::vector<int>{1, 0, 2, 3}));
}

TEST(LinearAssignment, RectangularLeavesRowsUnassigned) {
  Eigen::MatrixXd cost(3, 2);
  cost << 5, 1,  //
      1, 5,      //
      2, 2;
  // Row 2 costs 2 in either column, more than the 1 + 1 of rows 0 and 1 taking them.
  EXPECT_EQ(solveLinearAssignment(cost), (std::vector<int>{1, 0, -1}));
  EXPECT_EQ(solveLinearAssignment(cost.transpose()), (std::vector<int>{1, 0}));
}

TEST(LinearAssignment, TiesGiveAnOptimalAssignment) {
  const Eigen::MatrixXd flat = Eigen::MatrixXd::Constant(4, 4, 3.0);
  const std::vector<int> assignment = solveLinearAssignment(flat);
  expectValidAssignment(flat, assignment);
  EXPECT_DOUBLE_EQ(costOf(flat, assignment), 12.0);

  std::mt19937 rng(2);
  std::uniform_int_distribution<int> small(0, 2);
  for (int trial = 0; trial < 30; ++trial) {
    Eigen::MatrixXd cost(5, 6);
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 6; ++j) cost(i, j) = small(rng);
    }
    const std::vector<int> tied = solveLinearAssignment(cost);
    expectValidAssignment(cost, tied);
    EXPECT_DOUBLE_EQ(costOf(cost, tied), bruteForceMinimum(cost));
    EXPECT_EQ(solveLinearAssignment(cost), tied) << "not deterministic";
  }
}

TEST(LinearAssignment, EmptyAndInvalid) {
  EXPECT_TRUE(solveLinearAssignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(solveLinearAssignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
  EXPECT_EQ(solveLinearAssignment(Eigen::MatrixXd::Constant(1, 1, -7.0)), (std::vector<int>{0}));
  Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(3, 3);
  cost(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solveLinearAssignment(cost), Error);
  cost(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(solveLinearAssignment(cost), Error);
}

}  // namespace
}  // namespace aerial_lift
