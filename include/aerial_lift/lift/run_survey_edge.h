#pragma once
// The survey of a run's inventory: for a run of photos, the scene's photos (what they saw of each
// building: photo_coverage.h) and the survey area of its near-nadir photos; for any run, an area
// given as polygons instead; and the request (--within, --area) as the analyse stage records it.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/analytics/survey_area.h"
#include "aerial_lift/geometry/polygon.h"
#include "aerial_lift/pointcloud/point_chunk.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {

class Run;
struct RunFrame;

struct SurveyEdgeRequest {
  SurveyWithin within = SurveyWithin::survey;
  std::string area;  // polygons of the survey area (anything OGR reads); empty: the photos' area
};

// The union of the polygons of `source` over `coverage` (runCoverage()), in ENU. Errors as
// readFootprints, and one naming the source when no valid polygon lies over the data.
MultiPolygon readSurveyArea(const std::string& source, const MultiPolygon& coverage, const RunFrame& frame);

// What the analyse stage records of the request and its outcome: {"area_file", "within", "area"
// (the area's source: "photos", the file, or ""), "left_out"}; and the request read back from it
// (the default request when the run has no such record).
nlohmann::json surveyEdgeRecord(const SurveyEdgeRequest& request, const SurveyEdge& outcome);
SurveyEdgeRequest recordedSurveyEdge(const Run& run);

// The scene of a scene run, opened without reading its view files; nullopt for a run from point files.
std::optional<Scene> openRunScene(const Run& run);

// Sets each building's photo figures (photo_coverage.h).
void addPhotoCoverage(std::vector<Building>& buildings, const std::vector<View>& views);

struct RunSurveyArea {
  MultiPolygon area;   // ENU; empty: none
  std::string source;  // the --area file, "photos", or ""
};
// The request's area file, else for a scene run its near-nadir photos' area (taken at the median
// height of the ground-class `points`), else none. Errors as readSurveyArea.
RunSurveyArea runSurveyArea(const Run& run, const RunFrame& frame, const Scene* scene, const PointChunk& points,
                            const SurveyEdgeRequest& request);

}  // namespace aerial_lift
