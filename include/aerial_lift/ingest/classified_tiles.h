#pragma once
// An outside classified point cloud — airborne LiDAR, a contractor's photogrammetric cloud, last
// year's survey — delivered as one or more LAS / PLY tiles in a projected CRS, read as one cloud:
// positions converted to a local ENU frame at the cloud's centre (the frame the building analysis
// works in), LAS class codes mapped to the class table, and the georeference that takes the
// results back to the input CRS.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "aerial_lift/geo/crs.h"
#include "aerial_lift/geo/georeference.h"
#include "aerial_lift/geometry/polygon.h"
#include "aerial_lift/ingest/las_class_map.h"
#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

struct ClassifiedTile {
  std::filesystem::path path;
  std::uint64_t points = 0;
  std::string crs;               // the CRS the file records: "EPSG:h[+v]" from GeoTIFF keys, or its WKT;
                                 // empty when it has none
  Eigen::AlignedBox3d bounds;    // of its points, in the input CRS
};

struct ClassifiedCloud {
  PointChunk points;  // ENU metres; classes of the table; colours where every tile has them; building ids 0
  std::optional<Georeference> georeference;  // ENU origin at the cloud's centre; default CRS = the input's
  Crs crs;                                   // the input CRS
  std::vector<ClassifiedTile> tiles;
  // The union of the tiles' horizontal extents (their points' bounding rectangles, grown by 1 m so
  // that the seams between tiles close, within the whole cloud's rectangle), in ENU.
  MultiPolygon coverage;
  std::map<int, std::uint64_t> las_codes;  // points per LAS classification code
};

// Reads `files` (.las, .laz, or .ply with a `classification` property — or our labelled PLY, whose
// class ids its comments map to LAS codes). With `classes` optional, a PLY without one reads as LAS
// code 0 (never classified): a cloud to classify. The CRS is `crs_request` when given (crsFromDefinition), else
// each file's own (LAS: WKT or GeoTIFF keys, with a vertical key as EPSG:h+v; PLY: a "comment crs"
// line), which must agree between tiles. Errors name the file: unreadable, no classification, no CRS
// and no request, CRSs that differ, no points.
enum class TileClasses { required, optional };
ClassifiedCloud readClassifiedTiles(const std::vector<std::filesystem::path>& files, const std::string& crs_request,
                                    const LasClassMap& class_map, TileClasses classes = TileClasses::required);

}  // namespace aerial_lift
