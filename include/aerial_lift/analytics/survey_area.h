#pragma once
// The survey edge: the area a survey of photos covered, and the buildings of an inventory inside
// it. Buildings at the edge of the oblique views are seen from one side, in a few photos; the
// default inventory keeps what was really surveyed (the area, and outside it only complete
// buildings), and the rest on request, flagged partial.

#include <string>
#include <vector>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/analytics/building_quality.h"
#include "aerial_lift/geometry/polygon.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {

struct SurveyAreaOptions {
  // Photos whose optical axis is within this of straight down give their ground footprint.
  double max_off_nadir_deg = 20.0;
};

// ENU metres: the union of the ground footprints (the image corners' rays met with the plane
// z = ground_z) of the near-nadir photos; for a survey without any, the convex hull of the points
// where the photos' optical axes meet that plane. Empty when no photo looks down at all.
MultiPolygon surveyAreaOfPhotos(const std::vector<View>& views, double ground_z, const SurveyAreaOptions& options = {});

enum class SurveyWithin { survey, all };
// "survey" | "all"; Error naming the option otherwise.
SurveyWithin surveyWithinFromName(const std::string& name);
std::string surveyWithinName(SurveyWithin within);

// Marks each building inside `area` or not (its footprint centroid; for a roof at several heights
// also the centroid of any of its parts, which leaves the building partial at best), grades every building again
// (outside the area, a building whose roof at least as many photos see as see the roofs of three
// quarters of the buildings inside may be complete; the rest are partial at best) and, with
// SurveyWithin::survey, leaves out the buildings outside that are not complete (counted in
// inventory.survey.left_out). An empty area marks nothing and leaves every building in.
void applySurveyEdge(BuildingInventory& inventory, const MultiPolygon& area, const std::string& source,
                     SurveyWithin within, const QualityThresholds& thresholds = {});

}  // namespace aerial_lift
