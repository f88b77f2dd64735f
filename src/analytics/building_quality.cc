#include "aerial_lift/analytics/building_quality.h"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_set>

#include <Eigen/Geometry>

#include "aerial_lift/analytics/mesh_validation.h"
#include "triangle_tree.h"

namespace aerial_lift {
namespace {

std::string percent(double fraction) {
  return std::to_string(static_cast<int>(std::lround(100.0 * fraction))) + " %";
}

std::string metres(double value) {
  std::ostringstream text;
  text.precision(2);
  text << std::fixed << value << " m";
  return text.str();
}

}  // namespace

double meshRmse(const BuildingMesh& mesh, const std::vector<Eigen::Vector3d>& points) {
  const TriangleTree tree({&mesh});
  if (tree.empty() || points.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (const Eigen::Vector3d& p : points) sum += tree.squaredDistance(p);
  return std::sqrt(sum / static_cast<double>(points.size()));
}

double roofNodataFraction(const MultiPolygon& footprint, const std::vector<Eigen::Vector3d>& roof_points,
                          double spacing, double cell_m) {
  Eigen::AlignedBox2d box;
  for (const Polygon& part : footprint)
    for (const Eigen::Vector2d& p : part.outer.points) box.extend(p);
  const double cell = std::max(cell_m, 2.0 * spacing);
  if (box.isEmpty() || !(cell > 0)) return std::numeric_limits<double>::quiet_NaN();
  const auto columns = static_cast<std::int64_t>(std::ceil(box.sizes().x() / cell)) + 1;
  const auto rows = static_cast<std::int64_t>(std::ceil(box.sizes().y() / cell)) + 1;
  std::unordered_set<std::int64_t> occupied;
  for (const Eigen::Vector3d& p : roof_points) {
    const auto i = static_cast<std::int64_t>(std::floor((p.x() - box.min().x()) / cell));
    const auto j = static_cast<std::int64_t>(std::floor((p.y() - box.min().y()) / cell));
    if (i >= 0 && j >= 0 && i < columns && j < rows) occupied.insert(j * columns + i);
  }
  std::size_t inside = 0, empty = 0;
  for (std::int64_t j = 0; j < rows; ++j)
    for (std::int64_t i = 0; i < columns; ++i) {
      const Eigen::Vector2d centre = box.min() + cell * Eigen::Vector2d(i + 0.5, j + 0.5);
      if (!contains(footprint, centre)) continue;
      ++inside;
      empty += occupied.count(j * columns + i) ? 0 : 1;
    }
  return inside ? static_cast<double>(empty) / static_cast<double>(inside) : std::numeric_limits<double>::quiet_NaN();
}

std::string meshValidity(const BuildingMesh& mesh) {
  const MeshCheck check = checkMesh(mesh);
  return check.valid ? "valid" : check.problem;
}

void gradeQuality(Building& building, const QualityThresholds& t) {
  BuildingQuality& q = building.quality;
  std::vector<std::string> unreliable, partial;
  if (q.mean_confidence < t.min_confidence) unreliable.push_back("mean label confidence " + percent(q.mean_confidence));
  if (q.roof_nodata_fraction > t.max_nodata_unreliable)
    unreliable.push_back(percent(q.roof_nodata_fraction) + " of the roof without points");
  if (q.photos && *q.photos < t.min_photos) unreliable.push_back("roof seen by " + std::to_string(*q.photos) + (*q.photos == 1 ? " photo" : " photos"));
  if (q.roof_nodata_fraction > t.max_nodata_partial && q.roof_nodata_fraction <= t.max_nodata_unreliable)
    partial.push_back(percent(q.roof_nodata_fraction) + " of the roof without points");
  if (q.walls_seen_fraction && *q.walls_seen_fraction < t.min_walls_seen)
    partial.push_back(percent(*q.walls_seen_fraction) + " of the walls seen");
  if (q.in_survey_area_by_a_roof_part)
    partial.push_back("in the survey area by one of its " + std::to_string(building.roof_parts.size()) +
                      " roof parts only (may hold more than one building)");
  if (q.lod12_validity != "valid") partial.push_back("LoD1.2 " + (q.lod12_validity.empty() ? "missing" : "invalid: " + q.lod12_validity));
  if (q.lod22_validity.empty()) partial.push_back("no LoD2.2 roof");
  else if (q.lod22_validity != "valid") partial.push_back("LoD2.2 invalid: " + q.lod22_validity);
  if (q.rmse_lod22_m > t.max_rmse_lod22_m) partial.push_back("LoD2.2 fit error " + metres(q.rmse_lod22_m));
  // Outside the survey area only a building the photos saw as they saw the surveyed ones is complete.
  const bool seen_as_surveyed = q.photos && t.min_photos_outside > 0 && *q.photos >= t.min_photos_outside;
  if (q.in_survey_area && !*q.in_survey_area && (!seen_as_surveyed || !unreliable.empty() || !partial.empty()))
    partial.insert(partial.begin(), "outside the survey area");
  q.grade = !unreliable.empty() ? "unreliable" : !partial.empty() ? "partial" : "complete";
  q.notes.clear();
  for (const auto* group : {&unreliable, &partial})
    for (const std::string& note : *group) q.notes += (q.notes.empty() ? "" : "; ") + note;
}

}  // namespace aerial_lift
