#pragma once
// The 3DBAG-style roof type of a building from its roof planes: "flat" (one horizontal level),
// "slanted" (sloped planes only) or "multiple" (horizontal planes at several levels, or sloped and
// horizontal planes together). Planes too small to shape the roof (rooftop structures) do not count.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/analytics/building.h"

namespace aerial_lift {

struct RoofTypeOptions {
  double horizontal_slope_deg = 8.0;  // flatter planes are horizontal
  // A plane counts when it covers at least significant_share of the roof area and at least
  // significant_area_m2; the largest plane always counts.
  double significant_share = 0.15;
  double significant_area_m2 = 40.0;
  double level_difference_m = 0.5;    // horizontal planes further apart are different levels
  // Without planes: "flat" when the roof points' 10–90 percentile range is below flat_spread_m,
  // else "multiple".
  double flat_spread_m = 1.0;
};

// `centre` is where the heights of horizontal planes are compared (the footprint centroid);
// `roof_spread` the 10–90 percentile range of the roof points' z.
std::string classifyRoofType(const std::vector<RoofPlane>& planes, double roof_area_m2, const Eigen::Vector2d& centre,
                             double roof_spread, const RoofTypeOptions& options = {});

}  // namespace aerial_lift
