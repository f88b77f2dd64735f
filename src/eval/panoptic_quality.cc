#include "aerial_lift/eval/panoptic_quality.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <string>
#include <type_traits>
#include <unordered_set>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

using PairCounts = std::unordered_map<std::uint64_t, std::uint64_t>;
constexpr std::size_t kPointGrain = 1 << 16;  // points per parallel task

std::uint64_t pairKey(std::uint32_t predicted, std::uint32_t truth) {
  return (static_cast<std::uint64_t>(predicted) << 32) | truth;
}
std::uint32_t predictedOf(std::uint64_t key) { return static_cast<std::uint32_t>(key >> 32); }
std::uint32_t trueOf(std::uint64_t key) { return static_cast<std::uint32_t>(key & 0xffffffffu); }

// Counts n samples into `counts`, run-length encoded first so that a label map costs one hash
// update per run of equal pairs rather than per pixel. Returns false on a negative id.
template <typename P, typename T>
bool countSamples(const P* predicted, const T* truth, const std::uint8_t* mask, std::size_t n,
                  PairCounts& counts) {
  std::uint64_t run_key = 0, run_length = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (mask && !mask[i]) continue;
    if constexpr (std::is_signed_v<P>) {
      if (predicted[i] < 0) return false;
    }
    if constexpr (std::is_signed_v<T>) {
      if (truth[i] < 0) return false;
    }
    const std::uint64_t key =
        pairKey(static_cast<std::uint32_t>(predicted[i]), static_cast<std::uint32_t>(truth[i]));
    if (key == 0) continue;  // neither a predicted nor a true segment: tells nothing
    if (key == run_key) {
      ++run_length;
      continue;
    }
    if (run_length > 0) counts[run_key] += run_length;
    run_key = key;
    run_length = 1;
  }
  if (run_length > 0) counts[run_key] += run_length;
  return true;
}

template <typename P, typename T>
bool countRows(const cv::Mat& predicted, const cv::Mat& truth, const cv::Mat* mask,
               const tbb::blocked_range<int>& rows, PairCounts& counts) {
  for (int r = rows.begin(); r != rows.end(); ++r) {
    if (!countSamples(predicted.ptr<P>(r), truth.ptr<T>(r),
                      mask ? mask->ptr<std::uint8_t>(r) : nullptr,
                      static_cast<std::size_t>(truth.cols), counts))
      return false;
  }
  return true;
}

template <typename P>
bool countRowsFor(const cv::Mat& predicted, const cv::Mat& truth, const cv::Mat* mask,
                  const tbb::blocked_range<int>& rows, PairCounts& counts) {
  return truth.type() == CV_32SC1
             ? countRows<P, std::int32_t>(predicted, truth, mask, rows, counts)
             : countRows<P, std::uint16_t>(predicted, truth, mask, rows, counts);
}

std::string describe(const cv::Mat& image) {
  return std::to_string(image.cols) + "x" + std::to_string(image.rows) + " " +
         cv::typeToString(image.type());
}

bool isIdMap(const cv::Mat& image) { return image.type() == CV_32SC1 || image.type() == CV_16UC1; }

// Per-segment totals derived from the pair counts.
struct SegmentAreas {
  std::unordered_map<std::uint32_t, std::uint64_t> predicted, predicted_void, truth;
};

SegmentAreas segmentAreas(const PairCounts& pairs, TrueZero true_zero) {
  SegmentAreas areas;
  for (const auto& [key, count] : pairs) {
    const std::uint32_t p = predictedOf(key), t = trueOf(key);
    if (p != 0) {
      areas.predicted[p] += count;
      if (t == 0 && true_zero == TrueZero::void_region) areas.predicted_void[p] += count;
    }
    if (t != 0) areas.truth[t] += count;
  }
  return areas;
}

std::uint64_t valueOr0(const std::unordered_map<std::uint32_t, std::uint64_t>& map,
                       std::uint32_t id) {
  const auto it = map.find(id);
  return it == map.end() ? 0 : it->second;
}

std::vector<SegmentMatch> findMatches(const PairCounts& pairs, const SegmentAreas& areas) {
  std::vector<SegmentMatch> result;
  for (const auto& [key, intersection] : pairs) {
    const std::uint32_t p = predictedOf(key), t = trueOf(key);
    if (p == 0 || t == 0) continue;
    const std::uint64_t union_count = areas.predicted.at(p) - valueOr0(areas.predicted_void, p) +
                                      areas.truth.at(t) - intersection;
    if (2 * intersection > union_count)  // IoU > 0.5, decided in integers
      result.push_back(
          {p, t, static_cast<double>(intersection) / static_cast<double>(union_count)});
  }
  std::sort(result.begin(), result.end(),
            [](const SegmentMatch& a, const SegmentMatch& b) { return a.true_id < b.true_id; });
  return result;
}

// The mean number of segments on the other side holding >= 10 % of a segment's samples, over the
// segments (of one side, id != 0) that have at least one.
double meanOverlappingSegments(const PairCounts& pairs, const std::unordered_map<std::uint32_t, std::uint64_t>& areas,
                               bool of_true_segments) {
  std::unordered_map<std::uint32_t, int> counted;
  for (const auto& [key, count] : pairs) {
    const std::uint32_t p = predictedOf(key), t = trueOf(key);
    if (p == 0 || t == 0) continue;
    const std::uint32_t segment = of_true_segments ? t : p;
    if (10 * count >= areas.at(segment)) ++counted[segment];
  }
  if (counted.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (const auto& [segment, n] : counted) sum += n;
  return sum / static_cast<double>(counted.size());
}

}  // namespace

SegmentOverlap::SegmentOverlap(TrueZero true_zero) : true_zero_(true_zero) {}

void SegmentOverlap::add(const cv::Mat& predicted_ids, const cv::Mat& true_ids,
                         const cv::Mat* valid_mask) {
  if (!isIdMap(predicted_ids) || !isIdMap(true_ids))
    throw Error("panoptic quality: id maps must be CV_32SC1 or CV_16UC1, got " +
                describe(predicted_ids) + " and " + describe(true_ids));
  if (predicted_ids.size() != true_ids.size())
    throw Error("panoptic quality: predicted ids are " + describe(predicted_ids) +
                " but the true ids are " + describe(true_ids));
  if (valid_mask && (valid_mask->type() != CV_8UC1 || valid_mask->size() != true_ids.size()))
    throw Error("panoptic quality: the valid mask is " + describe(*valid_mask) + ", expected " +
                std::to_string(true_ids.cols) + "x" + std::to_string(true_ids.rows) + " CV_8UC1");
  tbb::enumerable_thread_specific<PairCounts> local;
  std::atomic<bool> negative{false};
  tbb::parallel_for(
      tbb::blocked_range<int>(0, true_ids.rows), [&](const tbb::blocked_range<int>& rows) {
        const bool fine = predicted_ids.type() == CV_32SC1
                              ? countRowsFor<std::int32_t>(predicted_ids, true_ids, valid_mask,
                                                           rows, local.local())
                              : countRowsFor<std::uint16_t>(predicted_ids, true_ids, valid_mask,
                                                            rows, local.local());
        if (!fine) negative.store(true, std::memory_order_relaxed);
      });
  if (negative.load()) throw Error("panoptic quality: negative segment id in an id map");
  for (const PairCounts& counts : local) absorb(counts);
}

void SegmentOverlap::add(const std::uint32_t* predicted_ids, const std::uint32_t* true_ids,
                         std::size_t n) {
  tbb::enumerable_thread_specific<PairCounts> local;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kPointGrain),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      countSamples(predicted_ids + range.begin(), true_ids + range.begin(), nullptr,
                                   range.size(), local.local());
                    });
  for (const PairCounts& counts : local) absorb(counts);
}

void SegmentOverlap::merge(const SegmentOverlap& other) {
  if (other.true_zero_ != true_zero_)
    throw Error("panoptic quality: cannot merge counts that treat true id 0 differently");
  absorb(other.pair_counts_);
}

void SegmentOverlap::absorb(const PairCounts& counts) {
  for (const auto& [key, count] : counts) pair_counts_[key] += count;
}

std::uint64_t SegmentOverlap::overlap(std::uint32_t predicted_id, std::uint32_t true_id) const {
  const auto it = pair_counts_.find(pairKey(predicted_id, true_id));
  return it == pair_counts_.end() ? 0 : it->second;
}

std::vector<SegmentMatch> SegmentOverlap::matches() const {
  return findMatches(pair_counts_, segmentAreas(pair_counts_, true_zero_));
}

PanopticResult SegmentOverlap::result() const {
  const SegmentAreas areas = segmentAreas(pair_counts_, true_zero_);
  const std::vector<SegmentMatch> matched = findMatches(pair_counts_, areas);
  PanopticResult result;
  result.true_segments = static_cast<int>(areas.truth.size());
  result.predicted_segments = static_cast<int>(areas.predicted.size());
  result.predicted_per_true = meanOverlappingSegments(pair_counts_, areas.truth, true);
  result.true_per_predicted = meanOverlappingSegments(pair_counts_, areas.predicted, false);
  result.true_positives = static_cast<int>(matched.size());
  result.false_negatives = result.true_segments - result.true_positives;
  std::unordered_set<std::uint32_t> matched_predictions;
  double iou_sum = 0.0;
  for (const SegmentMatch& match : matched) {
    matched_predictions.insert(match.predicted_id);
    iou_sum += match.iou;
  }
  for (const auto& [id, area] : areas.predicted) {
    if (matched_predictions.count(id)) continue;
    if (2 * valueOr0(areas.predicted_void, id) > area)
      ++result.ignored_predictions;
    else
      ++result.false_positives;
  }
  const double denominator =
      result.true_positives + 0.5 * result.false_positives + 0.5 * result.false_negatives;
  if (denominator == 0.0) {
    result.pq = result.sq = result.rq = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  result.pq = iou_sum / denominator;
  result.rq = result.true_positives / denominator;
  result.sq = result.true_positives > 0 ? iou_sum / result.true_positives : 0.0;
  return result;
}

}  // namespace aerial_lift
