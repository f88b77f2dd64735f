#include "aerial_lift/eval/confusion_matrix.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <limits>
#include <string>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

constexpr std::size_t kPointGrain = 1 << 16;  // points per parallel task

// Counts one run of samples into `counts` (class_count^2, row = truth); returns -1, or the first
// label outside the class table.
int countRun(const std::uint8_t* predicted, const std::uint8_t* truth, std::size_t n,
             int class_count, int ignore_label, std::uint64_t* counts) {
  const unsigned classes = static_cast<unsigned>(class_count);
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned t = truth[i];
    if (static_cast<int>(t) == ignore_label) continue;
    const unsigned p = predicted[i];
    if (t >= classes) return static_cast<int>(t);
    if (p >= classes) return static_cast<int>(p);
    ++counts[t * classes + p];
  }
  return -1;
}

}  // namespace

ConfusionMatrix::ConfusionMatrix(int class_count, int ignore_label)
    : class_count_(class_count), ignore_label_(ignore_label) {
  if (class_count < 1 || class_count > 256)
    throw Error("confusion matrix: class count " + std::to_string(class_count) + " outside 1..256");
  counts_.assign(static_cast<std::size_t>(class_count) * class_count, 0);
}

template <typename Range, typename CountChunk>
void ConfusionMatrix::countInParallel(const Range& range, CountChunk count_chunk) {
  const std::size_t cells = counts_.size();
  tbb::enumerable_thread_specific<std::vector<std::uint64_t>> local(
      [cells] { return std::vector<std::uint64_t>(cells, 0); });
  std::atomic<int> bad_label{-1};
  tbb::parallel_for(range, [&](const Range& chunk) {
    const int bad = count_chunk(chunk, local.local().data());
    if (bad >= 0) bad_label.store(bad, std::memory_order_relaxed);
  });
  if (bad_label.load() >= 0)
    throw Error("confusion matrix: label " + std::to_string(bad_label.load()) +
                " is outside the class table 0.." + std::to_string(class_count_ - 1));
  for (const auto& counts : local)
    for (std::size_t i = 0; i < cells; ++i) counts_[i] += counts[i];
}

void ConfusionMatrix::add(const cv::Mat& predicted, const cv::Mat& truth) {
  if (predicted.type() != CV_8UC1 || truth.type() != CV_8UC1)
    throw Error("confusion matrix: class maps must be 8-bit single-channel, got " +
                cv::typeToString(predicted.type()) + " and " + cv::typeToString(truth.type()));
  if (predicted.size() != truth.size())
    throw Error("confusion matrix: predicted map is " + std::to_string(predicted.cols) + "x" +
                std::to_string(predicted.rows) + " but the truth is " + std::to_string(truth.cols) +
                "x" + std::to_string(truth.rows));
  const std::size_t cols = static_cast<std::size_t>(truth.cols);
  countInParallel(tbb::blocked_range<int>(0, truth.rows), [&](const tbb::blocked_range<int>& rows,
                                                              std::uint64_t* counts) {
    for (int r = rows.begin(); r != rows.end(); ++r) {
      const int bad = countRun(predicted.ptr<std::uint8_t>(r), truth.ptr<std::uint8_t>(r), cols,
                               class_count_, ignore_label_, counts);
      if (bad >= 0) return bad;
    }
    return -1;
  });
}

void ConfusionMatrix::add(const std::uint8_t* predicted, const std::uint8_t* truth, std::size_t n) {
  countInParallel(tbb::blocked_range<std::size_t>(0, n, kPointGrain),
                  [&](const tbb::blocked_range<std::size_t>& range, std::uint64_t* counts) {
                    return countRun(predicted + range.begin(), truth + range.begin(), range.size(),
                                    class_count_, ignore_label_, counts);
                  });
}

void ConfusionMatrix::merge(const ConfusionMatrix& other) {
  if (other.class_count_ != class_count_ || other.ignore_label_ != ignore_label_)
    throw Error("confusion matrix: cannot merge a matrix of " + std::to_string(other.class_count_) +
                " classes (ignore " + std::to_string(other.ignore_label_) + ") into one of " +
                std::to_string(class_count_) + " classes (ignore " + std::to_string(ignore_label_) +
                ")");
  for (std::size_t i = 0; i < counts_.size(); ++i) counts_[i] += other.counts_[i];
}

void ConfusionMatrix::requireClass(int c) const {
  if (c < 0 || c >= class_count_)
    throw Error("confusion matrix: class " + std::to_string(c) + " outside 0.." +
                std::to_string(class_count_ - 1));
}

std::uint64_t ConfusionMatrix::count(int truth, int predicted) const {
  requireClass(truth);
  requireClass(predicted);
  return counts_[index(truth, predicted)];
}

std::uint64_t ConfusionMatrix::total() const {
  std::uint64_t sum = 0;
  for (std::uint64_t c : counts_) sum += c;
  return sum;
}

std::uint64_t ConfusionMatrix::truthCount(int c) const {
  requireClass(c);
  std::uint64_t sum = 0;
  for (int p = 0; p < class_count_; ++p) sum += counts_[index(c, p)];
  return sum;
}

std::uint64_t ConfusionMatrix::predictedCount(int c) const {
  requireClass(c);
  std::uint64_t sum = 0;
  for (int t = 0; t < class_count_; ++t) sum += counts_[index(t, c)];
  return sum;
}

double ConfusionMatrix::iou(int c) const {
  const std::uint64_t true_positives = count(c, c);
  const std::uint64_t union_count = truthCount(c) + predictedCount(c) - true_positives;
  if (union_count == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(true_positives) / static_cast<double>(union_count);
}

double ConfusionMatrix::meanIou() const {
  double sum = 0.0;
  int present = 0;
  for (int c = 0; c < class_count_; ++c) {
    if (c == ignore_label_ || truthCount(c) == 0) continue;
    sum += iou(c);
    ++present;
  }
  return present > 0 ? sum / present : std::numeric_limits<double>::quiet_NaN();
}

double ConfusionMatrix::accuracy() const {
  const std::uint64_t counted = total();
  if (counted == 0) return std::numeric_limits<double>::quiet_NaN();
  std::uint64_t right = 0;
  for (int c = 0; c < class_count_; ++c) right += counts_[index(c, c)];
  return static_cast<double>(right) / static_cast<double>(counted);
}

}  // namespace aerial_lift
