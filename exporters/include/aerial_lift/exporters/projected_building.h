#pragma once
// A building of the inventory checked and converted to the output CRS once, for all the writers:
// footprint rings and meshes with every vertex converted (not only the origin), and its attributes.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/exporters/building_attributes.h"
#include "aerial_lift/exporters/building_export_context.h"

namespace aerial_lift {

// Rings are open (the last point is not repeated); x, y, z in the output CRS.
struct ProjectedPolygon {
  std::vector<Eigen::Vector3d> outer;               // counter-clockwise in the CRS plane
  std::vector<std::vector<Eigen::Vector3d>> holes;  // clockwise
};

struct ProjectedBuilding {
  const Building* source = nullptr;
  std::vector<ProjectedPolygon> footprint;  // z: the ground height ground_z at each vertex
  BuildingMesh lod12;                       // vertices in the output CRS
  std::optional<BuildingMesh> lod22;
  std::vector<AttributeValue> attributes;   // in the order of buildingAttributes()
};

// Checks every building and converts it to context.crs, coordinates rounded to the millimetre.
// Throws Error "<destination>: building <id>: <problem>" for a repeated id, a footprint ring of
// fewer than 3 points or without area, a mesh without triangles, a triangle index out of range, or
// a surface count that differs from the triangle count.
std::vector<ProjectedBuilding> projectBuildings(const BuildingExportContext& context,
                                                const std::string& destination);

// Bounds of all footprints and meshes in the output CRS (empty when there is no building).
Eigen::AlignedBox3d projectedBounds(const std::vector<ProjectedBuilding>& buildings);

}  // namespace aerial_lift
