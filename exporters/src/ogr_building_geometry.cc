#include "aerial_lift/exporters/ogr_building_geometry.h"

#include <cpl_conv.h>

namespace aerial_lift {
namespace {

OGRLinearRing* ringGeometry(const std::vector<Eigen::Vector3d>& points, bool with_z) {
  auto* ring = new OGRLinearRing;
  for (const Eigen::Vector3d& p : points) {
    if (with_z)
      ring->addPoint(p.x(), p.y(), p.z());
    else
      ring->addPoint(p.x(), p.y());
  }
  ring->closeRings();
  return ring;
}

template <typename Surface>
std::unique_ptr<Surface> triangles(const BuildingMesh& mesh) {
  auto surface = std::make_unique<Surface>();
  for (const auto& triangle : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[triangle[0]];
    const Eigen::Vector3d& b = mesh.vertices[triangle[1]];
    const Eigen::Vector3d& c = mesh.vertices[triangle[2]];
    if (a == b || b == c || a == c) continue;
    auto* polygon = new OGRPolygon;
    polygon->addRingDirectly(ringGeometry({a, b, c}, true));
    surface->addGeometryDirectly(polygon);
  }
  return surface;
}

}  // namespace

std::unique_ptr<OGRMultiPolygon> footprintGeometry(const ProjectedBuilding& building, bool with_z) {
  auto footprint = std::make_unique<OGRMultiPolygon>();
  for (const ProjectedPolygon& part : building.footprint) {
    auto* polygon = new OGRPolygon;
    polygon->addRingDirectly(ringGeometry(part.outer, with_z));
    for (const auto& hole : part.holes) polygon->addRingDirectly(ringGeometry(hole, with_z));
    footprint->addGeometryDirectly(polygon);
  }
  return footprint;
}

std::unique_ptr<OGRMultiPolygon> meshMultiPolygon(const BuildingMesh& mesh) {
  return triangles<OGRMultiPolygon>(mesh);
}

std::unique_ptr<OGRPolyhedralSurface> meshPolyhedralSurface(const BuildingMesh& mesh) {
  return triangles<OGRPolyhedralSurface>(mesh);
}

std::string isoWkt(const OGRGeometry& geometry) {
  char* text = nullptr;
  geometry.exportToWkt(&text, wkbVariantIso);
  std::string wkt = text ? text : "";
  CPLFree(text);
  return wkt;
}

}  // namespace aerial_lift
