#include "aerial_lift/field/contrastive_loss.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <unordered_map>
#include <vector>

namespace aerial_lift {

ContrastiveLoss contrastiveLoss(const Eigen::MatrixXf& fast, const Eigen::MatrixXf& slow,
                                const std::vector<std::uint32_t>& segments, const ContrastiveLossConfig& config,
                                float scale, Eigen::MatrixXf& fast_gradient) {
  ContrastiveLoss loss;
  const Eigen::Index n = fast.cols();
  if (n == 0) return loss;
  // Squared distances between every fast and every slow embedding.
  const Eigen::VectorXf fast_norms = fast.colwise().squaredNorm().transpose();
  const Eigen::RowVectorXf slow_norms = slow.colwise().squaredNorm();
  Eigen::MatrixXf distance = -2.0f * fast.transpose() * slow;
  distance.colwise() += fast_norms;
  distance.rowwise() += slow_norms;
  const Eigen::MatrixXf logits = -distance / config.temperature;

  // Mean slow embedding of each segment (the concentration targets).
  std::unordered_map<std::uint32_t, std::pair<Eigen::VectorXf, int>> centres;
  for (Eigen::Index j = 0; j < n; ++j) {
    auto& c = centres.try_emplace(segments[j], Eigen::VectorXf::Zero(slow.rows()), 0).first->second;
    c.first += slow.col(j);
    ++c.second;
  }
  for (auto& [id, c] : centres) c.first /= static_cast<float>(c.second);

  // Rows are independent: each thread takes whole rows (one gradient column each), and the losses
  // are summed in row order afterwards, so the result does not depend on the thread count.
  std::vector<double> contrastive(static_cast<std::size_t>(n)), concentration(static_cast<std::size_t>(n));
  tbb::enumerable_thread_specific<std::vector<double>> weights(std::vector<double>(static_cast<std::size_t>(n)));
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 64), [&](const tbb::blocked_range<Eigen::Index>& rows) {
    std::vector<double>& a = weights.local();
    for (Eigen::Index i = rows.begin(); i < rows.end(); ++i) {
      const float top = logits.row(i).maxCoeff();
      double all = 0.0, same = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        a[static_cast<std::size_t>(j)] = std::exp(double(logits(i, j) - top));
        all += a[static_cast<std::size_t>(j)];
        if (segments[j] == segments[i]) same += a[static_cast<std::size_t>(j)];
      }
      contrastive[static_cast<std::size_t>(i)] = std::log(all) - std::log(same);
      // d(logit_ij)/d(fast_i) = -2 (fast_i - slow_j) / tau; weights: softmax over all minus over same.
      Eigen::VectorXf d = Eigen::VectorXf::Zero(fast.rows());
      for (Eigen::Index j = 0; j < n; ++j) {
        double coefficient = a[static_cast<std::size_t>(j)] / all;
        if (segments[j] == segments[i]) coefficient -= a[static_cast<std::size_t>(j)] / same;
        d += static_cast<float>(coefficient) * (-2.0f / config.temperature) * (fast.col(i) - slow.col(j));
      }
      const Eigen::VectorXf offset = fast.col(i) - centres.at(segments[i]).first;
      concentration[static_cast<std::size_t>(i)] = offset.squaredNorm();
      d += config.concentration_weight * 2.0f * offset;
      fast_gradient.col(i) += scale * d;
    }
  });
  for (Eigen::Index i = 0; i < n; ++i) {
    loss.contrastive += contrastive[static_cast<std::size_t>(i)];
    loss.concentration += concentration[static_cast<std::size_t>(i)];
  }
  return loss;
}

}  // namespace aerial_lift
