#include "aerial_lift/analytics/roof_type.h"

#include <algorithm>

#include "aerial_lift/analytics/roof_planes.h"

namespace aerial_lift {

std::string classifyRoofType(const std::vector<RoofPlane>& planes, double roof_area_m2, const Eigen::Vector2d& centre,
                             double roof_spread, const RoofTypeOptions& options) {
  if (planes.empty()) return roof_spread < options.flat_spread_m ? "flat" : "multiple";
  const auto largest = std::max_element(planes.begin(), planes.end(),
                                        [](const RoofPlane& a, const RoofPlane& b) { return a.area_m2 < b.area_m2; });
  std::vector<double> levels;
  bool sloped = false;
  for (auto plane = planes.begin(); plane != planes.end(); ++plane) {
    const bool significant = plane == largest || (plane->area_m2 >= options.significant_share * roof_area_m2 &&
                                                  plane->area_m2 >= options.significant_area_m2);
    if (!significant) continue;
    if (plane->slope_deg >= options.horizontal_slope_deg)
      sloped = true;
    else
      levels.push_back(planeZ(plane->plane, centre));
  }
  if (sloped) return levels.empty() ? "slanted" : "multiple";
  const auto [low, high] = std::minmax_element(levels.begin(), levels.end());
  return *high - *low > options.level_difference_m ? "multiple" : "flat";
}

}  // namespace aerial_lift
