#pragma once
// Panoptic Lifting's instance loss (Siddiqui et al., CVPR 2023): the instance head predicts K slot
// logits; in each group of pixels (one view) the segments are matched to slots by linear assignment
// (Hungarian, cost = minus the segment's mean slot probability) and the pixels are then supervised
// with cross-entropy towards their segment's slot.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace aerial_lift {

// logits: K x n (rendered); segments: n ids. Adds d(loss)/d(logits) * scale to `gradient`; returns
// the cross-entropy summed over the pixels.
double assignmentLoss(const Eigen::MatrixXf& logits, const std::vector<std::uint32_t>& segments, float scale,
                      Eigen::MatrixXf& gradient);

}  // namespace aerial_lift
