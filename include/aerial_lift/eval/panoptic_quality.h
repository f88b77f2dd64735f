#pragma once
// Scene-level panoptic quality (PQ^scene, Panoptic Lifting, CVPR 2023) of instance ids over all
// test views or labelled points, from sparse counts of (predicted, true) overlaps.

#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <unordered_map>
#include <vector>

namespace aerial_lift {

// What a true id of 0 means.
enum class TrueZero {
  // Unlabelled (COCO panoptic's VOID, Panoptic Lifting's void): those samples are removed from a
  // predicted segment's area before its IoU, and a predicted segment lying more than half in
  // void is not counted as a false positive.
  void_region,
  // Labelled "no instance here" (e.g. ground in a building-id map): those samples count against a
  // predicted segment like any other miss; unlabelled samples are then left out with the mask.
  background,
};

struct PanopticResult {
  // NaN when there is no segment at all (TP + FP + FN = 0). SQ is 0 when TP = 0.
  double pq = 0.0, sq = 0.0, rq = 0.0;
  int true_positives = 0, false_positives = 0, false_negatives = 0;
  int ignored_predictions = 0;  // unmatched predicted segments lying more than half in void
  int true_segments = 0, predicted_segments = 0;
  // Fragmentation: the mean, over true segments that share at least a tenth of their samples with
  // some predicted segment, of how many predicted segments do (1 = never split); and the same for
  // predicted segments and true ones (1 = never merged). NaN without such segments.
  double predicted_per_true = 0.0, true_per_predicted = 0.0;
};

struct SegmentMatch {
  std::uint32_t predicted_id = 0, true_id = 0;
  double iou = 0.0;
};

// PQ^scene: every sample added (the pixels of all test views, concatenated, or the points) is
// pooled; a segment is the set of samples with one id (ids must denote the same instance in every
// view; id 0 is no segment). A predicted segment P and a true segment T match when
//   IoU = |P and T| / (|P| - |P in void| + |T| - |P and T|) > 0.5,
// which makes matches unique. TP = matches, FN = unmatched true segments, FP = unmatched predicted
// segments except those with more than half of their samples in void (COCO panopticapi's rule: one
// exactly half in void is a false positive). PQ = sum of matched IoUs / (TP + FP/2 + FN/2) = SQ x
// RQ with SQ = sum of IoUs / TP and RQ = TP / (TP + FP/2 + FN/2). Segments carry no class: add the
// ids of one class (buildings), or ids made unique across classes (raw SAM masks made unique per
// view). Memory grows with the number of distinct (predicted, true) pairs, not with the id range.
class SegmentOverlap {
 public:
  explicit SegmentOverlap(TrueZero true_zero = TrueZero::void_region);

  // Id maps of one view: CV_32SC1 (non-negative) or CV_16UC1 each, the same size; `valid_mask`
  // (CV_8UC1, same size) leaves out the samples where it is 0. Anything else is an Error, and then
  // nothing of this call is counted.
  void add(const cv::Mat& predicted_ids, const cv::Mat& true_ids,
           const cv::Mat* valid_mask = nullptr);
  // n labelled points.
  void add(const std::uint32_t* predicted_ids, const std::uint32_t* true_ids, std::size_t n);
  // Adds another accumulator's counts (same TrueZero, else Error).
  void merge(const SegmentOverlap& other);

  // Samples with this predicted and this true id.
  std::uint64_t overlap(std::uint32_t predicted_id, std::uint32_t true_id) const;
  // The matched pairs (IoU > 0.5), by increasing true id.
  std::vector<SegmentMatch> matches() const;
  PanopticResult result() const;

 private:
  using PairCounts = std::unordered_map<std::uint64_t, std::uint64_t>;
  void absorb(const PairCounts& counts);

  TrueZero true_zero_;
  PairCounts pair_counts_;  // key: predicted id << 32 | true id
};

}  // namespace aerial_lift
