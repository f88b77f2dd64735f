#pragma once
// A building of the inventory, as the analysis derives it from the labelled dense points and every
// building exporter (CityJSON, GeoJSON, GeoPackage, PostGIS, CSV, report, meshes) consumes it.
// Geometry is in the scene's local ENU frame in metres (z up); exporters convert every vertex to
// the output CRS. Heights, areas and volumes are true ground metres.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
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

// A region of the roof at its own height (roof_parts.h).
struct RoofPart {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // ENU metres, of the part's cells
  double area_m2 = 0.0;                                // in the ground plan
  double roof_z_50p = 0.0;                             // median height of its cells
};

// How far a building's figures can be trusted (3DBAG's b3_* attributes): fit errors, validity, data
// coverage and, for a cloud made from photos, how well the survey saw it. NaN / nullopt / empty
// where a figure does not apply (no LoD2.2 roof, a cloud not made from photos, no survey area).
struct BuildingQuality {
  double rmse_lod12_m = std::numeric_limits<double>::quiet_NaN();  // roof points to the LoD1.2 solid (3DBAG b3_rmse_lod12)
  double rmse_lod22_m = std::numeric_limits<double>::quiet_NaN();  // roof points to the LoD2.2 solid
  std::string lod12_validity;  // "valid" or the first problem (mesh_validation.h); empty: no mesh
  std::string lod22_validity;
  double roof_nodata_fraction = std::numeric_limits<double>::quiet_NaN();  // footprint cells without a roof point (b3_nodata_fractie)
  double mean_confidence = std::numeric_limits<double>::quiet_NaN();       // of its points' labels, 0..1
  std::optional<int> photos;                 // photos that see at least half its roof
  std::optional<double> walls_seen_fraction;  // share of its wall area seen by at least two photos
  std::optional<bool> in_survey_area;        // footprint centroid, or a roof part's, inside the survey area
  std::string grade;                         // "complete", "partial" or "unreliable" (building_quality.h)
  std::string notes;                         // why it is not complete, "; "-separated
  bool in_survey_area_by_a_roof_part = false;  // in the area by a roof part only: the id may hold a building outside too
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
  std::vector<RoofPart> roof_parts;    // the roof's regions at clearly different heights, largest first
  BuildingMesh lod12;                  // footprint extruded from ground_z to roof_z_70p (always)
  std::optional<BuildingMesh> lod22;   // roof planes where they were found
  BuildingQuality quality;
};

// An official footprint that gave no building, and why (too few points, no usable outline).
struct SkippedFootprint {
  std::string footprint_id;
  std::size_t points = 0;  // building points inside it
  std::string reason;
};

// The area the survey covered and which buildings the inventory keeps of it (survey_area.h).
struct SurveyEdge {
  MultiPolygon area;           // ENU metres; empty when there is none (a cloud without photos or --area)
  std::string source;          // "photos" (the near-nadir photos' ground footprints), an --area file, or ""
  std::string within;          // "survey" or "all"
  std::size_t left_out = 0;    // buildings outside the area and not complete, not listed (within "survey")
};

struct BuildingInventory {
  std::vector<Building> buildings;
  std::vector<SkippedFootprint> skipped;
  SurveyEdge survey;
};

}  // namespace aerial_lift
