#include "aerial_lift/eval/building_errors.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "aerial_lift/core/error.h"
#include "aerial_lift/geometry/polygon_boolean.h"

namespace aerial_lift {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::unordered_map<std::uint32_t, const BuildingFacts*> indexById(
    const std::vector<BuildingFacts>& buildings, const char* which) {
  std::unordered_map<std::uint32_t, const BuildingFacts*> index;
  index.reserve(buildings.size());
  for (const BuildingFacts& building : buildings) {
    if (!index.emplace(building.id, &building).second)
      throw Error(std::string("building errors: ") + which + " building id " +
                  std::to_string(building.id) + " appears twice");
  }
  return index;
}

const BuildingFacts& lookUp(const std::unordered_map<std::uint32_t, const BuildingFacts*>& index,
                            std::uint32_t id, const char* which) {
  const auto it = index.find(id);
  if (it == index.end())
    throw Error(std::string("building errors: match names ") + which + " building " +
                std::to_string(id) + ", which is not in the list");
  return *it->second;
}

double median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  const std::size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + middle, values.end());
  const double upper = values[middle];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + middle);
  return 0.5 * (lower + upper);
}

double mean(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / values.size();
}

}  // namespace

BuildingErrorSummary compareBuildings(
    const std::vector<BuildingFacts>& truth, const std::vector<BuildingFacts>& predicted,
    const std::vector<std::pair<std::uint32_t, std::uint32_t>>& matches) {
  const auto true_index = indexById(truth, "true");
  const auto predicted_index = indexById(predicted, "predicted");
  std::vector<std::pair<const BuildingFacts*, const BuildingFacts*>> pairs;
  pairs.reserve(matches.size());
  std::unordered_set<std::uint32_t> used_predicted, used_true;
  for (const auto& [predicted_id, true_id] : matches) {
    if (!used_predicted.insert(predicted_id).second || !used_true.insert(true_id).second)
      throw Error("building errors: predicted building " + std::to_string(predicted_id) +
                  " / true building " + std::to_string(true_id) + " is matched twice");
    pairs.emplace_back(&lookUp(predicted_index, predicted_id, "predicted"),
                       &lookUp(true_index, true_id, "true"));
  }

  BuildingErrorSummary summary;
  summary.true_count = static_cast<int>(truth.size());
  summary.predicted_count = static_cast<int>(predicted.size());
  summary.matched_count = static_cast<int>(pairs.size());
  summary.matched_fraction =
      truth.empty() ? kNaN : static_cast<double>(pairs.size()) / static_cast<double>(truth.size());
  summary.rows.resize(pairs.size());
  // Exact polygon overlays are the costly part: one task per matched building.
  tbb::parallel_for(std::size_t{0}, pairs.size(), [&](std::size_t i) {
    const BuildingFacts& p = *pairs[i].first;
    const BuildingFacts& t = *pairs[i].second;
    BuildingErrorRow& row = summary.rows[i];
    row.predicted_id = p.id;
    row.true_id = t.id;
    try {
      row.footprint_iou = iou(p.footprint, t.footprint);
    } catch (const Error& e) {
      throw Error("building errors: predicted building " + std::to_string(p.id) +
                  " vs true building " + std::to_string(t.id) + ": " + e.what());
    }
    row.height_error_m = p.height - t.height;
    row.area_error_pct =
        t.footprint_area_m2 > 0.0
            ? 100.0 * (p.footprint_area_m2 - t.footprint_area_m2) / t.footprint_area_m2
            : kNaN;
  });

  std::vector<double> ious, abs_height_errors, abs_area_errors;
  for (const BuildingErrorRow& row : summary.rows) {
    ious.push_back(row.footprint_iou);
    abs_height_errors.push_back(std::abs(row.height_error_m));
    if (std::isfinite(row.area_error_pct)) abs_area_errors.push_back(std::abs(row.area_error_pct));
  }
  summary.median_footprint_iou = median(ious);
  summary.mean_footprint_iou = mean(ious);
  summary.median_abs_height_error_m = median(abs_height_errors);
  summary.mean_abs_height_error_m = mean(abs_height_errors);
  summary.median_abs_area_error_pct = median(abs_area_errors);
  return summary;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> matchByOverlap(const SegmentOverlap& overlap) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> result;
  for (const SegmentMatch& match : overlap.matches())
    result.emplace_back(match.predicted_id, match.true_id);
  return result;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> matchByOverlap(
    const std::vector<std::uint32_t>& predicted_ids, const std::vector<std::uint32_t>& true_ids) {
  if (predicted_ids.size() != true_ids.size())
    throw Error("building matching: " + std::to_string(predicted_ids.size()) +
                " predicted building ids for " + std::to_string(true_ids.size()) + " points");
  SegmentOverlap overlap(TrueZero::background);
  overlap.add(predicted_ids.data(), true_ids.data(), predicted_ids.size());
  return matchByOverlap(overlap);
}

}  // namespace aerial_lift
