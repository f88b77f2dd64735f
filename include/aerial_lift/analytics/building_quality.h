#pragma once
// The quality figures of a building that its own points give (fit error of each LoD, mesh
// validity, roof coverage, label confidence), and the grade that sums up all of its quality
// figures — those and the survey's (survey_area.h) — by the thresholds below.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/analytics/building.h"

namespace aerial_lift {

// Root mean square distance (m) from the points to the nearest triangle of the mesh (3DBAG's
// b3_rmse_lod*: the roof points against each LoD); NaN without points or triangles.
double meshRmse(const BuildingMesh& mesh, const std::vector<Eigen::Vector3d>& points);

// Share of the footprint without roof points (3DBAG's b3_nodata_fractie): the footprint in square
// cells of max(cell_m, 2 x spacing) — about four points a cell where the roof was sampled at that
// spacing — and the share of the cells whose centre lies inside that hold no roof point. NaN for a
// footprint that holds no cell centre.
double roofNodataFraction(const MultiPolygon& footprint, const std::vector<Eigen::Vector3d>& roof_points,
                          double spacing, double cell_m);

// "valid", or the first problem checkMesh finds.
std::string meshValidity(const BuildingMesh& mesh);

// A building is "unreliable" when any of the first group holds, else "partial" when any of the
// second holds, else "complete". Figures that are absent (NaN, nullopt) do not count.
struct QualityThresholds {
  // unreliable
  double min_confidence = 0.5;          // mean label confidence below this
  double max_nodata_unreliable = 0.5;   // more than half the roof without points
  int min_photos = 2;                   // seen by fewer photos than a stereo pair
  // partial (besides: an invalid LoD1.2, no valid LoD2.2, and outside the survey area — unless the
  // photos saw the building as they saw the surveyed ones: at least min_photos_outside photos and
  // nothing else amiss; then it is complete wherever it stands)
  double max_nodata_partial = 0.2;
  double min_walls_seen = 0.25;  // walls hidden from the photos, or not walls at all (a piece of a larger roof)
  double max_rmse_lod22_m = 1.0;
  int min_photos_outside = 0;    // set from the survey (survey_area.h); 0: outside is always partial
};

// Sets quality.grade and quality.notes from the building's quality figures.
void gradeQuality(Building& building, const QualityThresholds& thresholds = {});

}  // namespace aerial_lift
