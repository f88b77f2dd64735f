#pragma once
// The building inventory from the labelled dense points (3DBAG / roofer conventions): per building
// id its footprint, ground and roof heights, areas, volume, roof planes and roof type, and its
// LoD1.2 and LoD2.2 meshes. Buildings are analysed in parallel (TBB), with progress per building.

#include <cstddef>
#include <map>
#include <string>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/analytics/building_heights.h"
#include "aerial_lift/analytics/building_quality.h"
#include "aerial_lift/analytics/footprint.h"
#include "aerial_lift/analytics/isolated_points.h"
#include "aerial_lift/analytics/lod_meshes.h"
#include "aerial_lift/analytics/roof_parts.h"
#include "aerial_lift/analytics/roof_planes.h"
#include "aerial_lift/analytics/roof_raster.h"
#include "aerial_lift/analytics/roof_type.h"
#include "aerial_lift/geo/georeference.h"
#include "aerial_lift/pointcloud/point_chunk.h"
#include "aerial_lift/scene/class_table.h"

namespace aerial_lift {

struct BuildingAnalysisOptions {
  // Building ids with fewer points (of the building class) are not analysed; a building with an
  // official footprint needs only min_footprint_points (it is known to stand there).
  std::size_t min_points = 30;
  std::size_t min_footprint_points = 10;
  // Points whose normal has |n_z| above this are roof points, the others facade points (both
  // shape the footprint; only roof points give heights and planes).
  double roof_normal_z = 0.5;
  // MVS outliers: points with fewer than isolated_neighbours others within isolated_radius_scale
  // point spacings (in 3-D) are dropped before anything else.
  double isolated_radius_scale = 2.0;
  std::size_t isolated_neighbours = 2;
  FootprintOptions footprint;    // alpha scale, simplification, regularisation, fragment filters
  HeightOptions heights;         // ground buffer (4 m) and percentile, roof outliers, robust ends
  RoofPlaneOptions planes;       // region-growing thresholds
  RoofRasterOptions raster;      // 0.5 m cells for volume and roof area
  RoofPartOptions roof_parts;    // the raster's regions at clearly different heights
  RoofTypeOptions roof_type;
  Lod22Options lod22;
  double lod12_min_height_m = 0.5;  // LoD1.2 prisms are at least this tall
  // Where no ground point lies within the buffer, it is widened by factors of two up to this;
  // beyond it the building's lowest points (its facade foot) give the ground height.
  double max_ground_buffer_m = 32.0;
  QualityThresholds quality;     // the grade of each building (building_quality.h)
};

// An official outline (cadastre, BAG/BGT, OSM) that a building keeps instead of one traced from
// its points (3DBAG's way): in ENU metres, valid, and the id it carries into every building export.
struct GivenFootprint {
  MultiPolygon outline;
  std::string id;
};
// By building id.
using GivenFootprints = std::map<std::uint32_t, GivenFootprint>;

// `points` in the scene's ENU metres with classes and building ids (normals are estimated by PCA
// when absent). Buildings come out by increasing id; ids whose points do not make a footprint are
// left out. With `given`, every id in it keeps its outline and footprint id, and a given footprint
// that yields no building (too few points, no usable roof) is listed in the inventory's `skipped`
// with the reason; ids not in it are traced from their points as without. Throws Error when the
// chunk has no classes or no building ids.
BuildingInventory analyseBuildings(const PointChunk& points, const ClassTable& classes,
                                   const Georeference& georeference,
                                   const BuildingAnalysisOptions& options = {},
                                   const GivenFootprints& given = {});

}  // namespace aerial_lift
