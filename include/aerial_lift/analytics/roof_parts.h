#pragma once
// The parts of a roof that stand at clearly different heights: the regions of a building's roof
// raster whose neighbouring cells step less than half a storey. A building with a stepped roof has
// several; so has one id of the instance field that holds touching buildings of different heights
// (a row of houses). The geometry cannot tell those two apart, but where each part lies matters:
// a part inside the survey area makes the id a surveyed building even when its centroid is not.

#include <vector>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/analytics/roof_raster.h"

namespace aerial_lift {

struct RoofPartOptions {
  double max_step_m = 1.5;    // neighbouring cells closer in height than this are one part
  double min_area_m2 = 20.0;  // smaller regions (chimneys, dormers, raster noise) are no part
};

// The parts of `raster` (8-connected cells), largest first: the largest region always (a small
// roof is one part), the others from min_area_m2 on; empty for a raster without cells.
std::vector<RoofPart> roofParts(const RoofRaster& raster, const RoofPartOptions& options = {});

}  // namespace aerial_lift
