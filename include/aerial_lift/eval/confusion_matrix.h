#pragma once
// Semantic segmentation counts (truth class x predicted class) over test-view pixels or labelled
// points, and the IoU, mean IoU and accuracy the paper reports from them.

#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace aerial_lift {

class ConfusionMatrix {
 public:
  // Class ids are 0 .. class_count-1 (1 .. 256). Samples whose truth is ignore_label are skipped
  // (pass a value outside 0 .. class_count-1 to count every sample); a predicted ignore_label is
  // simply a wrong answer. Throws Error for a class_count outside 1 .. 256.
  explicit ConfusionMatrix(int class_count, int ignore_label = 0);

  // CV_8UC1 class maps of the same size, else Error. A label >= class_count in either map is an
  // Error, and then nothing of this call is counted.
  void add(const cv::Mat& predicted, const cv::Mat& truth);
  // The same for n labelled points.
  void add(const std::uint8_t* predicted, const std::uint8_t* truth, std::size_t n);
  // Adds another matrix's counts; it must have the same class count and ignore label, else Error.
  void merge(const ConfusionMatrix& other);

  int classCount() const { return class_count_; }
  int ignoreLabel() const { return ignore_label_; }
  // Samples with this truth and this prediction.
  std::uint64_t count(int truth, int predicted) const;
  // Samples counted (truth not ignored).
  std::uint64_t total() const;
  std::uint64_t truthCount(int c) const;
  std::uint64_t predictedCount(int c) const;

  // TP / (TP + FP + FN) of class c; NaN when c never occurs in truth or prediction.
  double iou(int c) const;
  // Mean of iou(c) over the classes present in the truth, the ignore label excluded; NaN if none.
  double meanIou() const;
  // Fraction of counted samples predicted right; NaN when nothing was counted.
  double accuracy() const;

 private:
  std::size_t index(int truth, int predicted) const {
    return static_cast<std::size_t>(truth) * class_count_ + predicted;
  }
  void requireClass(int c) const;
  // Counts chunks of `range` in parallel into per-thread tables (count_chunk returns -1, or a label
  // outside the table), then adds them to counts_, or throws and adds nothing.
  template <typename Range, typename CountChunk>
  void countInParallel(const Range& range, CountChunk count_chunk);

  int class_count_;
  int ignore_label_;
  std::vector<std::uint64_t> counts_;  // row = truth, column = prediction
};

}  // namespace aerial_lift
