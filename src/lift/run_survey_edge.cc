#include "aerial_lift/lift/run_survey_edge.h"

#include <cmath>

#include "aerial_lift/analytics/photo_coverage.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/quantile.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/geometry/polygon_boolean.h"
#include "aerial_lift/lift/run_footprints.h"
#include "aerial_lift/lift/run_frame.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace {

// The median height of the ground-class points; the median of all points where none is ground.
double groundHeight(const PointChunk& points, int ground_class) {
  std::vector<double> ground, all;
  for (std::size_t i = 0; i < points.size(); ++i) {
    all.push_back(points.positions[i].z());
    if (points.classes.size() == points.size() && points.classes[i] == ground_class) ground.push_back(points.positions[i].z());
  }
  if (all.empty()) return 0.0;
  return quantile(ground.empty() ? all : ground, 0.5);
}

}  // namespace

MultiPolygon readSurveyArea(const std::string& source, const MultiPolygon& coverage, const RunFrame& frame) {
  const FootprintRead read = readRunFootprints({source, ""}, coverage, frame);
  MultiPolygon parts;
  for (const OfficialFootprint& polygon : read.footprints) parts.insert(parts.end(), polygon.outline.begin(), polygon.outline.end());
  if (parts.empty()) throw Error(source + ": --area holds no valid polygon over the data");
  return unionOf(parts);
}

nlohmann::json surveyEdgeRecord(const SurveyEdgeRequest& request, const SurveyEdge& outcome) {
  return {{"area_file", request.area}, {"within", surveyWithinName(request.within)}, {"area", outcome.source},
          {"left_out", outcome.left_out}};
}

SurveyEdgeRequest recordedSurveyEdge(const Run& run) {
  SurveyEdgeRequest request;
  const nlohmann::json* stage = run.findStage("analyse");
  if (!stage || !stage->contains("survey")) return request;
  try {
    const nlohmann::json& survey = stage->at("survey");
    request.area = survey.at("area_file").get<std::string>();
    request.within = surveyWithinFromName(survey.at("within").get<std::string>());
  } catch (const std::exception& e) {
    throw fileError(run.folder() / "run.json", std::string("malformed analyse \"survey\" record: ") + e.what());
  }
  return request;
}

std::optional<Scene> openRunScene(const Run& run) {
  if (!run.hasScene()) return std::nullopt;
  SceneOpenOptions options;
  options.check_view_files = false;
  return Scene::open(run.sceneFolder(), options);
}

void addPhotoCoverage(std::vector<Building>& buildings, const std::vector<View>& views) {
  const std::vector<PhotoCoverage> coverage = photoCoverage(buildings, views);
  for (std::size_t k = 0; k < coverage.size(); ++k) {
    buildings[k].quality.photos = coverage[k].photos;
    if (std::isfinite(coverage[k].walls_seen_fraction)) buildings[k].quality.walls_seen_fraction = coverage[k].walls_seen_fraction;
  }
}

RunSurveyArea runSurveyArea(const Run& run, const RunFrame& frame, const Scene* scene, const PointChunk& points,
                            const SurveyEdgeRequest& request) {
  if (!request.area.empty()) return {readSurveyArea(request.area, runCoverage(run), frame), request.area};
  if (scene) return {surveyAreaOfPhotos(scene->views(), groundHeight(points, frame.classes.ground())), "photos"};
  return {};
}

}  // namespace aerial_lift
