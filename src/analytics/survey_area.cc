#include "aerial_lift/analytics/survey_area.h"

#include <cmath>
#include <optional>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/quantile.h"
#include "aerial_lift/geometry/polygon_boolean.h"

namespace aerial_lift {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A building outside the survey area is seen as the surveyed ones are when as many photos see its
// roof as see the roofs of three quarters of the buildings inside.
constexpr double kSurveyedPhotosQuantile = 0.25;

// Where the ray through `pixel` meets z = ground_z; nullopt when it does not go down.
std::optional<Eigen::Vector2d> groundPoint(const View& view, const Eigen::Vector2d& pixel, double ground_z) {
  const Eigen::Vector2d n = view.camera->pixelToNormalized(pixel);
  const Eigen::Vector3d direction = view.rotation.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0);
  if (!(direction.z() < -1e-3 * direction.norm())) return std::nullopt;
  const double t = (ground_z - view.center.z()) / direction.z();
  if (!(t > 0)) return std::nullopt;
  return (view.center + t * direction).head<2>();
}

Eigen::Vector3d opticalAxis(const View& view) { return view.rotation.transpose() * Eigen::Vector3d::UnitZ(); }

std::optional<Polygon> groundFootprint(const View& view, double ground_z) {
  const double w = view.width(), h = view.height();
  Polygon polygon;
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0), Eigen::Vector2d(w, h), Eigen::Vector2d(0, h)}) {
    const auto p = groundPoint(view, corner, ground_z);
    if (!p) return std::nullopt;
    polygon.outer.points.push_back(*p);
  }
  if (!(std::abs(signedArea(polygon.outer)) > 0)) return std::nullopt;
  orient(polygon);
  return polygon;
}

// Inside by its footprint centroid or, for a roof at several heights, by the centroid of one of
// its parts: an id that holds a surveyed building and one outside is kept (flagged), not lost.
void markInSurveyArea(Building& building, const MultiPolygon& area) {
  BuildingQuality& q = building.quality;
  q.in_survey_area = contains(area, centroid(building.footprint));
  q.in_survey_area_by_a_roof_part = false;
  if (*q.in_survey_area || building.roof_parts.size() < 2) return;
  for (const RoofPart& part : building.roof_parts)
    if (contains(area, part.centroid)) q.in_survey_area = q.in_survey_area_by_a_roof_part = true;
}

}  // namespace

MultiPolygon surveyAreaOfPhotos(const std::vector<View>& views, double ground_z, const SurveyAreaOptions& options) {
  const double min_down = std::cos(options.max_off_nadir_deg * kPi / 180.0);
  MultiPolygon footprints;
  std::vector<Eigen::Vector2d> axis_points;
  for (const View& view : views) {
    if (-opticalAxis(view).z() >= min_down)
      if (const auto footprint = groundFootprint(view, ground_z)) footprints.push_back(*footprint);
    if (const auto p = groundPoint(view, Eigen::Vector2d(view.camera->cx(), view.camera->cy()), ground_z))
      axis_points.push_back(*p);
  }
  return footprints.empty() ? convexHull(axis_points) : unionOf(footprints);
}

SurveyWithin surveyWithinFromName(const std::string& name) {
  if (name == "survey") return SurveyWithin::survey;
  if (name == "all") return SurveyWithin::all;
  throw Error("--within: \"" + name + "\" is neither survey nor all");
}

std::string surveyWithinName(SurveyWithin within) { return within == SurveyWithin::survey ? "survey" : "all"; }

void applySurveyEdge(BuildingInventory& inventory, const MultiPolygon& area, const std::string& source,
                     SurveyWithin within, const QualityThresholds& thresholds) {
  inventory.survey = {area, area.empty() ? std::string() : source, surveyWithinName(within), 0};
  std::vector<double> photos_inside;
  for (Building& building : inventory.buildings) {
    if (area.empty()) continue;
    markInSurveyArea(building, area);
    const BuildingQuality& q = building.quality;
    if (*q.in_survey_area && !q.in_survey_area_by_a_roof_part && q.photos) photos_inside.push_back(*q.photos);
  }
  QualityThresholds graded = thresholds;
  if (!photos_inside.empty())
    graded.min_photos_outside = static_cast<int>(std::ceil(quantile(photos_inside, kSurveyedPhotosQuantile)));
  std::vector<Building> kept;
  for (Building& building : inventory.buildings) {
    gradeQuality(building, graded);
    const bool outside = building.quality.in_survey_area && !*building.quality.in_survey_area;
    if (within == SurveyWithin::survey && outside && building.quality.grade != "complete")
      ++inventory.survey.left_out;
    else
      kept.push_back(std::move(building));
  }
  inventory.buildings = std::move(kept);
}

}  // namespace aerial_lift
