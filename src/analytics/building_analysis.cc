#include "aerial_lift/analytics/building_analysis.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/property_map.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "aerial_lift/analytics/building_quality.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "outline_regularisation.h"

namespace aerial_lift {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Neighbours of the PCA normal estimate for clouds without normals.
constexpr unsigned kNormalNeighbours = 12;

std::vector<Eigen::Vector3f> estimatedNormals(const std::vector<Eigen::Vector3d>& positions) {
  using PointWithNormal = std::pair<Kernel::Point_3, Kernel::Vector_3>;
  std::vector<PointWithNormal> points;
  const Eigen::Vector3d centre = positions.front();
  for (const Eigen::Vector3d& p : positions) {
    const Eigen::Vector3d d = p - centre;
    points.emplace_back(Kernel::Point_3(d.x(), d.y(), d.z()), Kernel::Vector_3(0, 0, 1));
  }
  if (points.size() > kNormalNeighbours)
    CGAL::pca_estimate_normals<CGAL::Sequential_tag>(
        points, kNormalNeighbours,
        CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PointWithNormal>())
            .normal_map(CGAL::Second_of_pair_property_map<PointWithNormal>()));
  std::vector<Eigen::Vector3f> normals;
  for (const auto& [point, normal] : points)
    normals.emplace_back(static_cast<float>(normal.x()), static_cast<float>(normal.y()), static_cast<float>(normal.z()));
  return normals;
}

MultiPolygon convexHullOf(const MultiPolygon& footprint) {
  std::vector<Eigen::Vector2d> points;
  for (const Polygon& part : footprint) points.insert(points.end(), part.outer.points.begin(), part.outer.points.end());
  return convexHull(points);
}

double largestPartDirection(const MultiPolygon& footprint) {
  const auto largest = std::max_element(footprint.begin(), footprint.end(),
                                        [](const Polygon& a, const Polygon& b) { return area(a) < area(b); });
  return dominantDirection(*largest);
}

class BuildingAnalyser {
 public:
  BuildingAnalyser(const PointChunk& points, const GroundPoints& ground, const Georeference& georeference,
                   const BuildingAnalysisOptions& options)
      : points_(points), ground_(ground), georeference_(georeference), options_(options) {}

  // The building, or nullopt with the reason in `failure`.
  std::optional<Building> analyse(std::uint32_t id, const std::vector<std::size_t>& indices,
                                  const GivenFootprint* given, std::string& failure) const {
    std::vector<Eigen::Vector3d> positions;
    std::vector<Eigen::Vector3f> normals;
    for (std::size_t i : indices) {
      positions.push_back(points_.positions[i]);
      if (!points_.normals.empty()) normals.push_back(points_.normals[i]);
    }
    if (normals.empty()) normals = estimatedNormals(positions);
    for (Eigen::Vector3f& n : normals)
      if (!(n.norm() > 1e-6f) || !n.allFinite()) n = Eigen::Vector3f::UnitZ();
    const auto is_roof = [&](const Eigen::Vector3f& n) { return std::abs(n.z()) > options_.roof_normal_z * n.norm(); };

    // The spacing of the roof points (facade points stack up in XY), then the outliers.
    std::vector<Eigen::Vector2d> all_xy, roof_xy;
    for (std::size_t k = 0; k < positions.size(); ++k) {
      all_xy.push_back(positions[k].head<2>());
      if (is_roof(normals[k])) roof_xy.push_back(positions[k].head<2>());
    }
    const double spacing = roof_xy.size() >= 10 ? pointSpacing(roof_xy) : pointSpacing(all_xy);
    if (!(spacing > 0)) {
      failure = "its points have no spacing (all at one place)";
      return std::nullopt;
    }
    {
      std::vector<Eigen::Vector3d> kept;
      std::vector<Eigen::Vector3f> kept_normals;
      for (std::size_t k : supportedPoints(positions, options_.isolated_radius_scale * spacing, options_.isolated_neighbours))
        kept.push_back(positions[k]), kept_normals.push_back(normals[k]);
      // Under a given outline, a roof that the outlier test would leave with fewer than 3 points keeps them all.
      if (!given || kept.size() >= 3) positions.swap(kept), normals.swap(kept_normals);
    }
    all_xy.clear();
    std::vector<std::size_t> roof_candidates;
    for (std::size_t k = 0; k < positions.size(); ++k) {
      all_xy.push_back(positions[k].head<2>());
      if (is_roof(normals[k])) roof_candidates.push_back(k);
    }
    Building building;
    building.id = id;
    building.n_points = indices.size();
    if (given) {
      building.footprint = given->outline;
      building.footprint_id = given->id;
    } else {
      building.footprint = extractFootprint(all_xy, spacing, options_.footprint);
    }
    if (building.footprint.empty()) {
      failure = "its points make no footprint";
      return std::nullopt;
    }

    // Roof points: non-facade points inside the footprint that agree with their neighbours.
    std::vector<Eigen::Vector3d> roof;
    std::vector<Eigen::Vector3f> roof_normals;
    for (std::size_t k : roof_candidates)
      if (contains(building.footprint, positions[k].head<2>())) roof.push_back(positions[k]), roof_normals.push_back(normals[k]);
    if (roof.size() < 3) {
      roof.clear(), roof_normals.clear();
      for (std::size_t k = 0; k < positions.size(); ++k)
        if (contains(building.footprint, positions[k].head<2>())) roof.push_back(positions[k]), roof_normals.push_back(normals[k]);
    }
    if (roof.size() < 3) {
      failure = "fewer than 3 roof points inside the footprint";
      return std::nullopt;
    }
    {
      std::vector<Eigen::Vector3d> kept;
      std::vector<Eigen::Vector3f> kept_normals;
      for (std::size_t k : consistentRoofPoints(roof, options_.heights))
        kept.push_back(roof[k]), kept_normals.push_back(roof_normals[k]);
      if (kept.size() >= 3) roof.swap(kept), roof_normals.swap(kept_normals);
    }
    // The roof percentiles: of the outlier-free roof points; under a given outline in a cloud that
    // came without normals (airborne LiDAR, which sees roofs, rarely walls), of every building point
    // inside it, as 3DBAG's b3_h_dak_* take the official building's points as they are.
    std::vector<double> roof_z;
    if (given && points_.normals.empty())
      for (std::size_t i : indices) roof_z.push_back(points_.positions[i].z());
    else
      for (const Eigen::Vector3d& p : roof) roof_z.push_back(p.z());

    building.ground_z = groundHeight(building.footprint, positions);
    const double roof_z_70p = percentile(roof_z, 70.0);
    auto lod12 = lod12Mesh(building.footprint, building.ground_z, roof_z_70p, options_.lod12_min_height_m);
    if (!lod12) {
      // Cannot happen for a valid, separated footprint; a convex footprint always extrudes. A given
      // outline is not replaced.
      if (given) {
        failure = "its outline does not extrude into a closed LoD1.2 solid";
        return std::nullopt;
      }
      building.footprint = convexHullOf(building.footprint);
      if (building.footprint.empty()) return std::nullopt;
      lod12 = lod12Mesh(building.footprint, building.ground_z, roof_z_70p, options_.lod12_min_height_m);
      if (!lod12) return std::nullopt;
    }
    building.lod12 = std::move(*lod12);
    building.footprint_area_m2 = area(building.footprint);
    building.point_density_per_m2 = static_cast<double>(roof.size()) / building.footprint_area_m2;

    const std::vector<DetectedPlane> planes = detectRoofPlanes(roof, roof_normals, options_.planes);
    const RoofRaster raster = rasteriseRoof(building.footprint, roof, planes, options_.raster);
    building.roof_parts = roofParts(raster, options_.roof_parts);
    std::vector<double> surface_z;
    for (float z : raster.z)
      if (!std::isnan(z)) surface_z.push_back(z);
    const RoofHeights heights = roofHeights(roof_z, surface_z, options_.heights);
    building.roof_z_min = heights.min;
    building.roof_z_50p = heights.p50;
    building.roof_z_70p = heights.p70;
    building.roof_z_max = heights.max;
    building.height = heights.max - building.ground_z;
    building.height_70p = heights.p70 - building.ground_z;

    const RoofAreas areas = rasterRoofAreas(raster, planes);
    const bool rastered = !surface_z.empty();
    building.volume_m3 = rastered ? rasterVolume(raster, building.ground_z)
                                  : building.footprint_area_m2 * std::max(0.0, heights.p50 - building.ground_z);
    building.roof_area_m2 = rastered ? areas.total : building.footprint_area_m2;
    for (std::size_t k = 0; k < planes.size(); ++k) {
      RoofPlane plane;
      plane.plane = planes[k].plane;
      plane.slope_deg = slopeDegrees(planes[k].plane);
      plane.area_m2 = rastered ? areas.per_plane[k] : 0.0;
      plane.points = planes[k].inliers.size();
      building.roof_planes.push_back(plane);
    }
    const Eigen::Vector2d centre = centroid(building.footprint);
    building.roof_type = classifyRoofType(building.roof_planes, building.roof_area_m2, centre,
                                          percentile(roof_z, 90) - percentile(roof_z, 10), options_.roof_type);
    building.lod22 = lod22Mesh(building.footprint, building.ground_z, building.roof_z_max, planes, raster, roof,
                               largestPartDirection(building.footprint), options_.lod22);
    building.centroid = georeference_.enuToGeodetic({centre.x(), centre.y(), building.ground_z});
    assessFromPoints(building, roof, spacing, indices);
    return building;
  }

 private:
  // The quality figures the building's own points give; graded (without the survey's figures).
  void assessFromPoints(Building& building, const std::vector<Eigen::Vector3d>& roof, double spacing,
                        const std::vector<std::size_t>& indices) const {
    BuildingQuality& q = building.quality;
    q.rmse_lod12_m = meshRmse(building.lod12, roof);
    q.lod12_validity = meshValidity(building.lod12);
    if (building.lod22) {
      q.rmse_lod22_m = meshRmse(*building.lod22, roof);
      q.lod22_validity = meshValidity(*building.lod22);
    }
    q.roof_nodata_fraction = roofNodataFraction(building.footprint, roof, spacing, options_.raster.cell_m);
    if (points_.confidences.size() == points_.size() && !indices.empty()) {
      double sum = 0.0;
      for (std::size_t i : indices) sum += points_.confidences[i];
      q.mean_confidence = sum / (255.0 * static_cast<double>(indices.size()));
    }
    gradeQuality(building, options_.quality);
  }

  // The ground percentile in the buffer, widened where it holds no ground point; else the foot
  // of the building's own points.
  double groundHeight(const MultiPolygon& footprint, const std::vector<Eigen::Vector3d>& positions) const {
    const HeightOptions& h = options_.heights;
    for (double buffer = h.ground_buffer_m; buffer <= std::max(h.ground_buffer_m, options_.max_ground_buffer_m); buffer *= 2)
      if (const auto z = ground_.heightAround(footprint, buffer, h.ground_percentile)) return *z;
    std::vector<double> z;
    for (const Eigen::Vector3d& p : positions) z.push_back(p.z());
    return percentile(std::move(z), 1.0);
  }

  const PointChunk& points_;
  const GroundPoints& ground_;
  const Georeference& georeference_;
  const BuildingAnalysisOptions& options_;
};

}  // namespace

BuildingInventory analyseBuildings(const PointChunk& points, const ClassTable& classes,
                                   const Georeference& georeference, const BuildingAnalysisOptions& options,
                                   const GivenFootprints& given) {
  if (points.classes.size() != points.size())
    throw Error("building analysis: the points carry no classes");
  if (points.building_ids.size() != points.size())
    throw Error("building analysis: the points carry no building ids");
  if (!points.normals.empty() && points.normals.size() != points.size())
    throw Error("building analysis: the points have " + std::to_string(points.normals.size()) + " normals for " +
                std::to_string(points.size()) + " positions");
  const int building_class = classes.building(), ground_class = classes.ground();
  if (building_class < 0) throw Error("building analysis: the class table has no building class");

  std::map<std::uint32_t, std::vector<std::size_t>> by_id;
  std::vector<Eigen::Vector3d> ground_points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points.positions[i].allFinite()) continue;
    const int c = points.classes[i];
    if (c == building_class && points.building_ids[i] != 0) by_id[points.building_ids[i]].push_back(i);
    else if (c == ground_class) ground_points.push_back(points.positions[i]);
  }
  BuildingInventory inventory;
  const auto givenFor = [&](std::uint32_t id) -> const GivenFootprint* {
    const auto found = given.find(id);
    return found == given.end() ? nullptr : &found->second;
  };
  const auto skip = [&](const GivenFootprint& footprint, std::size_t count, const std::string& reason) {
    inventory.skipped.push_back({footprint.id, count, reason});
  };
  for (const auto& [id, footprint] : given)
    if (!by_id.count(id)) skip(footprint, 0, "no building points inside");
  std::vector<std::pair<std::uint32_t, const std::vector<std::size_t>*>> work;
  for (const auto& [id, indices] : by_id) {
    const GivenFootprint* footprint = givenFor(id);
    const std::size_t needed = footprint ? options.min_footprint_points : options.min_points;
    if (indices.size() >= needed) work.emplace_back(id, &indices);
    else if (footprint)
      skip(*footprint, indices.size(),
           std::to_string(indices.size()) + " building points inside, fewer than " + std::to_string(needed));
  }

  const GroundPoints ground(std::move(ground_points));
  const BuildingAnalyser analyser(points, ground, georeference, options);
  std::vector<std::optional<Building>> results(work.size());
  std::vector<std::string> failures(work.size());
  Progress progress("buildings", work.size(), "buildings");
  tbb::parallel_for(std::size_t{0}, work.size(), [&](std::size_t k) {
    results[k] = analyser.analyse(work[k].first, *work[k].second, givenFor(work[k].first), failures[k]);
    progress.advance();
  });
  progress.finish();

  for (std::size_t k = 0; k < work.size(); ++k) {
    if (results[k]) inventory.buildings.push_back(std::move(*results[k]));
    else if (const GivenFootprint* footprint = givenFor(work[k].first)) skip(*footprint, work[k].second->size(), failures[k]);
  }
  return inventory;
}

}  // namespace aerial_lift
