#pragma once
// Building-statistics errors against ground-truth buildings: for the buildings matched between
// prediction and truth, footprint IoU, height error and footprint-area error, with summaries.

#include <cstdint>
#include <utility>
#include <vector>

#include "aerial_lift/eval/panoptic_quality.h"
#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

// One building as the analysis reports it (heights in metres, area in square metres).
struct BuildingFacts {
  std::uint32_t id = 0;
  MultiPolygon footprint;
  double ground_z = 0.0, roof_z_max = 0.0, height = 0.0, footprint_area_m2 = 0.0;
};

struct BuildingErrorRow {
  std::uint32_t predicted_id = 0, true_id = 0;
  double footprint_iou = 0.0;
  double height_error_m = 0.0;  // predicted height - true height
  double area_error_pct = 0.0;  // 100 (predicted area - true area) / true area; NaN if no true area
};

struct BuildingErrorSummary {
  int true_count = 0, predicted_count = 0, matched_count = 0;
  // Medians and means over the matched buildings (NaN when there are none); matched_fraction is
  // matched_count / true_count (NaN without true buildings).
  double matched_fraction = 0.0;
  double median_footprint_iou = 0.0, mean_footprint_iou = 0.0;
  double median_abs_height_error_m = 0.0, mean_abs_height_error_m = 0.0;
  double median_abs_area_error_pct = 0.0;  // over the rows with a defined area error
  std::vector<BuildingErrorRow> rows;      // in the order of the matches
};

// `matches` pairs (predicted id, true id). Ids must be unique within each list, every matched id
// must name a building of its list, and no building may be matched twice; else Error. Footprint
// IoUs are exact (polygon_boolean.h); an invalid footprint is an Error naming both buildings.
BuildingErrorSummary compareBuildings(
    const std::vector<BuildingFacts>& truth, const std::vector<BuildingFacts>& predicted,
    const std::vector<std::pair<std::uint32_t, std::uint32_t>>& matches);

// The (predicted id, true id) pairs whose segments overlap with IoU > 0.5 (see SegmentOverlap).
std::vector<std::pair<std::uint32_t, std::uint32_t>> matchByOverlap(const SegmentOverlap& overlap);
// The same from per-point building ids (0 = not a building: treated as background, not void).
std::vector<std::pair<std::uint32_t, std::uint32_t>> matchByOverlap(
    const std::vector<std::uint32_t>& predicted_ids, const std::vector<std::uint32_t>& true_ids);

}  // namespace aerial_lift
