// The instance losses' analytic gradients against central finite differences.

#include <gtest/gtest.h>

#include <random>

#include "aerial_lift/field/assignment_loss.h"
#include "aerial_lift/field/contrastive_loss.h"

namespace aerial_lift {
namespace {

Eigen::MatrixXf randomMatrix(int rows, int cols, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> normal;
  Eigen::MatrixXf m(rows, cols);
  for (int i = 0; i < m.size(); ++i) m.data()[i] = normal(random);
  return m;
}

TEST(ContrastiveLoss, GradientMatchesFiniteDifferences) {
  const Eigen::MatrixXf slow = randomMatrix(4, 9, 1);
  Eigen::MatrixXf fast = randomMatrix(4, 9, 2);
  const std::vector<std::uint32_t> segments{1, 1, 2, 2, 2, 3, 1, 3, 2};
  ContrastiveLossConfig config;
  config.temperature = 0.5f;
  config.concentration_weight = 0.3f;
  auto loss = [&](const Eigen::MatrixXf& f) {
    Eigen::MatrixXf unused = Eigen::MatrixXf::Zero(f.rows(), f.cols());
    const ContrastiveLoss l = contrastiveLoss(f, slow, segments, config, 1.0f, unused);
    return l.contrastive + config.concentration_weight * l.concentration;
  };
  Eigen::MatrixXf gradient = Eigen::MatrixXf::Zero(fast.rows(), fast.cols());
  contrastiveLoss(fast, slow, segments, config, 1.0f, gradient);
  const float h = 1e-3f;
  for (int k = 0; k < fast.size(); ++k) {
    Eigen::MatrixXf shifted = fast;
    shifted.data()[k] += h;
    const double plus = loss(shifted);
    shifted.data()[k] -= 2 * h;
    const double minus = loss(shifted);
    EXPECT_NEAR(gradient.data()[k], (plus - minus) / (2 * h), 5e-3) << k;
  }
}

TEST(ContrastiveLoss, SeparatedSegmentsCostLessThanMixedOnes) {
  Eigen::MatrixXf separated(2, 4), mixed(2, 4);
  separated << 0, 0, 5, 5, 0, 0, 5, 5;
  mixed << 0, 5, 0, 5, 0, 5, 0, 5;
  const std::vector<std::uint32_t> segments{1, 1, 2, 2};
  Eigen::MatrixXf g = Eigen::MatrixXf::Zero(2, 4);
  const double good = contrastiveLoss(separated, separated, segments, {}, 1.0f, g).contrastive;
  const double bad = contrastiveLoss(mixed, mixed, segments, {}, 1.0f, g).contrastive;
  EXPECT_LT(good, 0.01);
  EXPECT_GT(bad, 1.0);
}

TEST(AssignmentLoss, GradientMatchesFiniteDifferencesForTheMatchedSlots) {
  const Eigen::MatrixXf logits = randomMatrix(5, 8, 3);
  const std::vector<std::uint32_t> segments{7, 7, 9, 9, 9, 4, 4, 7};
  Eigen::MatrixXf gradient = Eigen::MatrixXf::Zero(5, 8);
  assignmentLoss(logits, segments, 1.0f, gradient);
  // The matching is piecewise constant: small steps keep it, so the loss is smooth around here.
  auto loss = [&](const Eigen::MatrixXf& l) {
    Eigen::MatrixXf unused = Eigen::MatrixXf::Zero(5, 8);
    return assignmentLoss(l, segments, 1.0f, unused);
  };
  const float h = 1e-3f;
  for (int k = 0; k < logits.size(); ++k) {
    Eigen::MatrixXf shifted = logits;
    shifted.data()[k] += h;
    const double plus = loss(shifted);
    shifted.data()[k] -= 2 * h;
    const double minus = loss(shifted);
    EXPECT_NEAR(gradient.data()[k], (plus - minus) / (2 * h), 2e-3) << k;
  }
}

TEST(AssignmentLoss, MatchesSegmentsToDistinctSlots) {
  // Segment 1 prefers slot 2, segment 2 prefers slot 0: the loss is low only with that matching.
  Eigen::MatrixXf logits = Eigen::MatrixXf::Zero(3, 4);
  logits(2, 0) = logits(2, 1) = 6.0f;
  logits(0, 2) = logits(0, 3) = 6.0f;
  Eigen::MatrixXf gradient = Eigen::MatrixXf::Zero(3, 4);
  EXPECT_LT(assignmentLoss(logits, {1, 1, 2, 2}, 1.0f, gradient), 0.05);
}

}  // namespace
}  // namespace aerial_lift
