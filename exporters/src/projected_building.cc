#include "aerial_lift/exporters/projected_building.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "aerial_lift/core/error.h"
#include "aerial_lift/geo/crs_transform.h"
#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {
namespace {

class BuildingChecker {
 public:
  BuildingChecker(const std::string& destination, const Building& building)
      : prefix_(destination + ": building " + std::to_string(building.id) + ": ") {}

  void footprint(const MultiPolygon& footprint) const {
    if (footprint.empty()) fail("empty footprint");
    for (const Polygon& polygon : footprint) {
      ring(polygon.outer, "footprint outer ring");
      for (const Ring& hole : polygon.holes) ring(hole, "footprint hole");
      if (!(area(polygon) > 0.0)) fail("footprint part without area");
    }
  }

  void mesh(const BuildingMesh& mesh, const std::string& name) const {
    if (mesh.triangles.empty()) fail(name + " has no triangles");
    if (mesh.surfaces.size() != mesh.triangles.size())
      fail(name + " has " + std::to_string(mesh.surfaces.size()) + " surface types for " +
           std::to_string(mesh.triangles.size()) + " triangles");
    for (const Eigen::Vector3d& vertex : mesh.vertices)
      if (!vertex.allFinite()) fail(name + " has a vertex that is not finite");
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      for (std::uint32_t index : mesh.triangles[t])
        if (index >= mesh.vertices.size())
          fail(name + " triangle " + std::to_string(t) + " refers to vertex " +
               std::to_string(index) + " of " + std::to_string(mesh.vertices.size()));
  }

  [[noreturn]] void fail(const std::string& problem) const { throw Error(prefix_ + problem); }

 private:
  void ring(const Ring& ring, const std::string& name) const {
    if (ring.points.size() < 3)
      fail(name + " has " + std::to_string(ring.points.size()) + " points (3 at least)");
    for (const Eigen::Vector2d& point : ring.points)
      if (!point.allFinite()) fail(name + " has a point that is not finite");
  }

  std::string prefix_;
};

Eigen::Vector3d roundToMillimetre(const Eigen::Vector3d& point) {
  return (point * 1000.0).array().round().matrix() / 1000.0;
}

std::vector<Eigen::Vector3d> projectRing(const Ring& ring, double z, bool counter_clockwise,
                                         const CrsTransform& transform) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(ring.points.size());
  for (const Eigen::Vector2d& p : ring.points) points.emplace_back(p.x(), p.y(), z);
  transform.fromEnu(points);
  Ring plane;
  for (Eigen::Vector3d& point : points) {
    point = roundToMillimetre(point);
    plane.points.push_back(point.head<2>());
  }
  if ((signedArea(plane) > 0.0) != counter_clockwise) std::reverse(points.begin(), points.end());
  return points;
}

BuildingMesh projectMesh(const BuildingMesh& mesh, const CrsTransform& transform) {
  BuildingMesh projected = mesh;
  transform.fromEnu(projected.vertices);
  for (Eigen::Vector3d& vertex : projected.vertices) vertex = roundToMillimetre(vertex);
  return projected;
}

}  // namespace

std::vector<ProjectedBuilding> projectBuildings(const BuildingExportContext& context,
                                                const std::string& destination) {
  const CrsTransform transform(context.georeference, context.crs);
  std::set<std::uint32_t> ids;
  std::vector<ProjectedBuilding> projected;
  projected.reserve(context.inventory.buildings.size());
  for (const Building& building : context.inventory.buildings) {
    const BuildingChecker check(destination, building);
    if (!ids.insert(building.id).second) check.fail("the id is used by another building too");
    check.footprint(building.footprint);
    check.mesh(building.lod12, "lod12");
    if (building.lod22) check.mesh(*building.lod22, "lod22");
    try {
      ProjectedBuilding out;
      out.source = &building;
      for (const Polygon& polygon : building.footprint) {
        ProjectedPolygon part;
        part.outer = projectRing(polygon.outer, building.ground_z, true, transform);
        for (const Ring& hole : polygon.holes)
          part.holes.push_back(projectRing(hole, building.ground_z, false, transform));
        out.footprint.push_back(std::move(part));
      }
      out.lod12 = projectMesh(building.lod12, transform);
      if (building.lod22) out.lod22 = projectMesh(*building.lod22, transform);
      out.attributes = buildingAttributeValues(building, transform, centroid(building.footprint));
      projected.push_back(std::move(out));
    } catch (const Error& e) {
      check.fail(e.what());
    }
  }
  return projected;
}

Eigen::AlignedBox3d projectedBounds(const std::vector<ProjectedBuilding>& buildings) {
  Eigen::AlignedBox3d bounds;
  for (const ProjectedBuilding& building : buildings) {
    for (const ProjectedPolygon& part : building.footprint)
      for (const Eigen::Vector3d& point : part.outer) bounds.extend(point);
    for (const Eigen::Vector3d& vertex : building.lod12.vertices) bounds.extend(vertex);
    if (building.lod22)
      for (const Eigen::Vector3d& vertex : building.lod22->vertices) bounds.extend(vertex);
  }
  return bounds;
}

}  // namespace aerial_lift
