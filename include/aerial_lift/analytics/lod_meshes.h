#pragma once
// The building solids of 3DBAG: LoD1.2, the footprint (with its courtyards) extruded from the
// ground to one roof height, and LoD2.2, the footprint under roof planes — either the lower
// envelope of the planes (gable, hip, shed and flat roofs) or a partition of the footprint into
// plane regions split along the step lines found between them (stepped and mixed roofs). Every
// mesh returned is closed, 2-manifold, outward-oriented and passes checkMesh.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/analytics/roof_planes.h"
#include "aerial_lift/analytics/roof_raster.h"

namespace aerial_lift {

struct Lod22Options {
  // A roof point is explained by a roof model when within fit_tolerance_m of it; a model must
  // explain min_explained of the roof points. The envelope is preferred unless the partition
  // explains at least prefer_partition_gain more.
  double fit_tolerance_m = 0.5;
  double min_explained = 0.75;
  double prefer_partition_gain = 0.02;
  // Planes with fewer than envelope_min_share of the roof points take no part in the envelope.
  double envelope_min_share = 0.05;
  // Neighbouring plane regions whose heights differ by more than step_min_m at their boundary
  // are separated by a wall; its line is fitted to the boundary samples (at least
  // step_min_samples within step_tolerance_m of the line).
  double step_min_m = 0.5;
  double step_tolerance_m = 0.75;
  std::size_t step_min_samples = 6;
  // Sanity bounds on the roof: at least min_wall_m above the floor, at most max_above_m above
  // roof_z_max.
  double min_wall_m = 0.3;
  double max_above_m = 3.0;
};

// The prism from floor_z up to roof_z (at least min_height_m above the floor). The footprint must
// be valid with rings that do not touch (extractFootprint's output); nullopt if the mesh fails
// checkMesh nonetheless.
std::optional<BuildingMesh> lod12Mesh(const MultiPolygon& footprint, double floor_z, double roof_z,
                                      double min_height_m = 0.5);

// nullopt when there are no planes, when no roof model explains the points well enough, or when
// no valid mesh results. `dominant_direction` (radians) orients the step lines of rectilinear
// buildings; roof_points are those the planes' inliers index.
std::optional<BuildingMesh> lod22Mesh(const MultiPolygon& footprint, double floor_z, double roof_z_max,
                                      const std::vector<DetectedPlane>& planes, const RoofRaster& raster,
                                      const std::vector<Eigen::Vector3d>& roof_points, double dominant_direction,
                                      const Lod22Options& options = {});

}  // namespace aerial_lift
