#pragma once
// Contrastive Lift's losses (Bhalgat et al., NeurIPS 2023) on rendered instance embeddings:
// the slow-fast contrastive loss — each fast embedding is pulled towards the slow embeddings of
// pixels of its own segment and pushed from the others (similarity -||a - b||^2 / tau) — plus the
// concentration loss pulling it to its segment's mean slow embedding. Slow embeddings come from an
// EMA copy of the head and receive no gradient.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace aerial_lift {

struct ContrastiveLossConfig {
  float temperature = 0.1f;
  float concentration_weight = 0.1f;
};

struct ContrastiveLoss {
  double contrastive = 0.0;
  double concentration = 0.0;
};

// One group of pixels whose segment ids are comparable (one view, or a whole batch when ids are
// consistent across views). fast, slow: dims x n; segments: n ids. Adds d(loss)/d(fast) * scale to
// `fast_gradient` and returns the losses summed over the group's pixels.
ContrastiveLoss contrastiveLoss(const Eigen::MatrixXf& fast, const Eigen::MatrixXf& slow,
                                const std::vector<std::uint32_t>& segments, const ContrastiveLossConfig& config,
                                float scale, Eigen::MatrixXf& fast_gradient);

}  // namespace aerial_lift
