#include "synthetic_city.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "aerial_lift/core/error.h"
#include "aerial_lift/geometry/polygon_boolean.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift::testing {
namespace {

double median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

PointChunk truthLabelledPoints(const std::filesystem::path& scene_path) {
  const Scene scene = Scene::open(scene_path, {false});
  PointChunk points = readAllPoints(*scene.openDensePoints());
  PlyReader labels(scene_path / "gt" / "points.ply");
  PointChunk truth = readAllPoints(labels);
  points.classes = std::move(truth.classes);
  points.building_ids = std::move(truth.building_ids);
  if (points.classes.size() != points.size() || points.building_ids.size() != points.size())
    throw Error("gt/points.ply does not label every dense point");
  return points;
}

std::vector<TrueBuilding> truthBuildings(const std::filesystem::path& scene, const Georeference& georeference) {
  return readTrueBuildings(scene / "gt" / "buildings.geojson", georeference);
}

CityFigures compareWithTruth(const BuildingInventory& inventory, const std::vector<TrueBuilding>& truth) {
  std::map<std::uint32_t, const Building*> by_id;
  for (const Building& b : inventory.buildings) by_id[b.id] = &b;
  CityFigures figures;
  std::vector<double> ious, height_errors, volume_errors;
  std::size_t same_type = 0, with_lod22 = 0;
  for (const TrueBuilding& t : truth) {
    if (!t.in_survey_area) continue;
    ++figures.compared;
    const auto it = by_id.find(t.id);
    if (it == by_id.end()) {
      ious.push_back(0.0);
      continue;
    }
    const Building& b = *it->second;
    ++figures.found;
    ious.push_back(iou(b.footprint, t.footprint));
    height_errors.push_back(std::abs(b.height - t.height));
    volume_errors.push_back(std::abs(b.volume_m3 - t.volume_m3) / t.volume_m3);
    same_type += b.roof_type == t.roof_type ? 1 : 0;
    with_lod22 += b.lod22 ? 1 : 0;
  }
  figures.median_iou = median(ious);
  figures.median_height_error = median(height_errors);
  figures.median_volume_error = median(volume_errors);
  if (figures.found > 0) {
    figures.roof_type_agreement = static_cast<double>(same_type) / static_cast<double>(figures.found);
    figures.lod22_share = static_cast<double>(with_lod22) / static_cast<double>(figures.found);
  }
  return figures;
}

std::string describe(const CityFigures& f) {
  std::ostringstream text;
  text << f.found << " of " << f.compared << " buildings found; median footprint IoU " << f.median_iou
       << ", median |height error| " << f.median_height_error << " m, median volume error "
       << 100 * f.median_volume_error << " %, roof type agreement " << 100 * f.roof_type_agreement
       << " %, LoD2.2 for " << 100 * f.lod22_share << " %";
  return text.str();
}

}  // namespace aerial_lift::testing
