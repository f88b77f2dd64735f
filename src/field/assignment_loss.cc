#include "aerial_lift/field/assignment_loss.h"

#include <cmath>
#include <map>

#include "aerial_lift/cluster/linear_assignment.h"

namespace aerial_lift {

double assignmentLoss(const Eigen::MatrixXf& logits, const std::vector<std::uint32_t>& segments, float scale,
                      Eigen::MatrixXf& gradient) {
  const Eigen::Index slots = logits.rows(), n = logits.cols();
  if (n == 0) return 0.0;
  Eigen::MatrixXf probability(slots, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::VectorXf e = (logits.col(i).array() - logits.col(i).maxCoeff()).exp();
    probability.col(i) = e / e.sum();
  }
  std::map<std::uint32_t, int> index;
  for (std::uint32_t s : segments) index.emplace(s, 0);
  int next = 0;
  for (auto& [id, k] : index) k = next++;
  Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(next, slots);
  Eigen::VectorXd sizes = Eigen::VectorXd::Zero(next);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int row = index.at(segments[i]);
    cost.row(row) -= probability.col(i).cast<double>().transpose();
    sizes[row] += 1;
  }
  for (int row = 0; row < next; ++row) cost.row(row) /= sizes[row];
  const std::vector<int> slot_of = solveLinearAssignment(cost);
  double loss = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const int slot = slot_of[index.at(segments[i])];
    if (slot < 0) continue;  // more segments than slots: the rest go unsupervised this step
    loss -= std::log(std::max(probability(slot, i), 1e-12f));
    Eigen::VectorXf d = probability.col(i);
    d[slot] -= 1.0f;
    gradient.col(i) += scale * d;
  }
  return loss;
}

}  // namespace aerial_lift
