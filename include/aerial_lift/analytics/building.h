#pragma once
// A building of the inventory, as the analysis derives it from the labelled dense points and every
// building exporter (CityJSON, GeoJSON, GeoPackage, PostGIS, CSV, report, meshes) consumes it.
// Geometry is in the scene's local ENU frame in metres (z up); exporters convert every vertex to
// the output CRS. Heights, areas and volumes are true ground metres.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aerial_lift/geo/geodetic_point.h"
#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

enum class SurfaceType { Ground, Wall, Roof };

// A closed, consistently oriented (outward normals) triangle mesh with one semantic surface type
// per triangle.
struct BuildingMesh {
  std::vector<Eigen::Vector3d> vertices;             // ENU metres
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<SurfaceType> surfaces;                 // one per triangle
};

struct RoofPlane {
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();  // a x + b y + c z + d = 0, (a, b, c) unit, c > 0
  double slope_deg = 0.0;
  double area_m2 = 0.0;    // area of the roof part it covers (3-D, along the slope)
  std::size_t points = 0;
};

struct Building {
  std::uint32_t id = 0;
  std::string footprint_id;  // the official footprint's id (e.g. BAG identificatie) where one gave the outline
  MultiPolygon footprint;  // ENU metres, valid, outer rings CCW, holes CW (courtyards)
  double ground_z = 0.0;   // 5th percentile of ground points within 4 m of the footprint (3DBAG b3_h_maaiveld)
  double roof_z_min = 0.0, roof_z_50p = 0.0, roof_z_70p = 0.0, roof_z_max = 0.0;
  double height = 0.0;      // roof_z_max - ground_z
  double height_70p = 0.0;  // roof_z_70p - ground_z
  double footprint_area_m2 = 0.0;
  double roof_area_m2 = 0.0;
  double volume_m3 = 0.0;
  std::size_t n_points = 0;
  double point_density_per_m2 = 0.0;
  GeodeticPoint centroid;   // WGS 84 of the footprint centroid
  std::string roof_type;    // "flat" | "slanted" | "multiple"
  std::vector<RoofPlane> roof_planes;
  BuildingMesh lod12;                  // footprint extruded from ground_z to roof_z_70p (always)
  std::optional<BuildingMesh> lod22;   // roof planes where they were found
};

// An official footprint that gave no building, and why (too few points, no usable outline).
struct SkippedFootprint {
  std::string footprint_id;
  std::size_t points = 0;  // building points inside it
  std::string reason;
};

struct BuildingInventory {
  std::vector<Building> buildings;
  std::vector<SkippedFootprint> skipped;
};

}  // namespace aerial_lift
