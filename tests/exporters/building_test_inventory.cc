#include "building_test_inventory.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift::testing {
namespace {

Ring ring(std::initializer_list<Eigen::Vector2d> points) { return Ring{std::vector<Eigen::Vector2d>(points)}; }

// The prism of a rectilinear footprint from z0 to z1, built on the grid of its vertex
// coordinates: two triangles per covered cell at the bottom and the top, a wall quad on every cell
// side that borders the outside. Every edge is shared by exactly two triangles.
BuildingMesh extrudeRectilinear(const MultiPolygon& footprint, double z0, double z1) {
  std::set<double> xs_set, ys_set;
  for (const Polygon& polygon : footprint) {
    for (const auto& p : polygon.outer.points) xs_set.insert(p.x()), ys_set.insert(p.y());
    for (const Ring& hole : polygon.holes)
      for (const auto& p : hole.points) xs_set.insert(p.x()), ys_set.insert(p.y());
  }
  const std::vector<double> xs(xs_set.begin(), xs_set.end()), ys(ys_set.begin(), ys_set.end());
  const int nx = static_cast<int>(xs.size()) - 1, ny = static_cast<int>(ys.size()) - 1;
  const auto inside = [&](int i, int j) {
    if (i < 0 || j < 0 || i >= nx || j >= ny) return false;
    return contains(footprint, Eigen::Vector2d((xs[i] + xs[i + 1]) / 2, (ys[j] + ys[j + 1]) / 2));
  };
  BuildingMesh mesh;
  std::map<std::tuple<int, int, int>, std::uint32_t> ids;
  const auto vertex = [&](int i, int j, int level) {
    const auto key = std::make_tuple(i, j, level);
    const auto found = ids.find(key);
    if (found != ids.end()) return found->second;
    const auto id = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.emplace_back(xs[i], ys[j], level ? z1 : z0);
    ids.emplace(key, id);
    return id;
  };
  const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, SurfaceType type) {
    mesh.triangles.push_back({a, b, c});
    mesh.surfaces.push_back(type);
  };
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      if (!inside(i, j)) continue;
      add(vertex(i, j, 0), vertex(i + 1, j + 1, 0), vertex(i + 1, j, 0), SurfaceType::Ground);
      add(vertex(i, j, 0), vertex(i, j + 1, 0), vertex(i + 1, j + 1, 0), SurfaceType::Ground);
      add(vertex(i, j, 1), vertex(i + 1, j, 1), vertex(i + 1, j + 1, 1), SurfaceType::Roof);
      add(vertex(i, j, 1), vertex(i + 1, j + 1, 1), vertex(i, j + 1, 1), SurfaceType::Roof);
      // Cell sides counter-clockwise (a -> b) with the neighbour across each.
      const int sides[4][6] = {{i, j, i + 1, j, i, j - 1},
                               {i + 1, j, i + 1, j + 1, i + 1, j},
                               {i + 1, j + 1, i, j + 1, i, j + 1},
                               {i, j + 1, i, j, i - 1, j}};
      for (const auto& s : sides) {
        if (inside(s[4], s[5])) continue;
        add(vertex(s[0], s[1], 0), vertex(s[2], s[3], 0), vertex(s[2], s[3], 1), SurfaceType::Wall);
        add(vertex(s[0], s[1], 0), vertex(s[2], s[3], 1), vertex(s[0], s[1], 1), SurfaceType::Wall);
      }
    }
  }
  return mesh;
}

// A house over (x0,y0)-(x1,y1): walls up to the eaves, two roof planes meeting at a ridge along x.
BuildingMesh gableHouse(double x0, double y0, double x1, double y1, double ground, double eave,
                        double ridge) {
  const double ym = (y0 + y1) / 2;
  BuildingMesh mesh;
  mesh.vertices = {{x0, y0, ground}, {x1, y0, ground}, {x1, y1, ground}, {x0, y1, ground},  // 0-3
                   {x0, y0, eave},   {x1, y0, eave},   {x1, y1, eave},   {x0, y1, eave},    // 4-7
                   {x0, ym, ridge},  {x1, ym, ridge}};                                        // 8-9
  const std::vector<std::pair<std::array<std::uint32_t, 3>, SurfaceType>> faces = {
      {{0, 2, 1}, SurfaceType::Ground}, {{0, 3, 2}, SurfaceType::Ground},
      {{0, 1, 5}, SurfaceType::Wall},   {{0, 5, 4}, SurfaceType::Wall},    // south
      {{2, 3, 7}, SurfaceType::Wall},   {{2, 7, 6}, SurfaceType::Wall},    // north
      {{1, 2, 6}, SurfaceType::Wall},   {{1, 6, 5}, SurfaceType::Wall},    // east gable
      {{5, 6, 9}, SurfaceType::Wall},
      {{3, 0, 4}, SurfaceType::Wall},   {{3, 4, 7}, SurfaceType::Wall},    // west gable
      {{7, 4, 8}, SurfaceType::Wall},
      {{4, 5, 9}, SurfaceType::Roof},   {{4, 9, 8}, SurfaceType::Roof},    // south slope
      {{6, 7, 8}, SurfaceType::Roof},   {{6, 8, 9}, SurfaceType::Roof}};   // north slope
  for (const auto& [triangle, type] : faces) {
    mesh.triangles.push_back(triangle);
    mesh.surfaces.push_back(type);
  }
  return mesh;
}

void setFlatFigures(Building& b, double ground, double roof, std::size_t points) {
  b.ground_z = ground;
  b.roof_z_min = b.roof_z_50p = b.roof_z_70p = b.roof_z_max = roof;
  b.height = b.height_70p = roof - ground;
  b.footprint_area_m2 = area(b.footprint);
  b.roof_area_m2 = b.footprint_area_m2;
  b.volume_m3 = b.footprint_area_m2 * (roof - ground);
  b.n_points = points;
  b.point_density_per_m2 = static_cast<double>(points) / b.footprint_area_m2;
  b.roof_type = "flat";
  RoofPlane plane;
  plane.plane = Eigen::Vector4d(0, 0, 1, -roof);
  plane.area_m2 = b.roof_area_m2;
  plane.points = points;
  b.roof_planes = {plane};
  b.lod12 = extrudeRectilinear(b.footprint, ground, roof);
}

void setCentroid(Building& b, const Georeference& georeference) {
  const Eigen::Vector2d c = centroid(b.footprint);
  b.centroid = georeference.enuToGeodetic(Eigen::Vector3d(c.x(), c.y(), b.ground_z));
}

}  // namespace

Georeference shenzhenGeoreference() { return Georeference::atOrigin(22.5431, 113.9366, 0.0); }
Georeference sydneyGeoreference() { return Georeference::atOrigin(-33.8688, 151.2093, 30.0); }

BuildingInventory testInventory(const Georeference& georeference) {
  Building box;
  box.id = 1;
  box.footprint = {Polygon{ring({{0, 0}, {20, 0}, {20, 12}, {0, 12}}), {}}};
  setFlatFigures(box, 2.0, 14.0, 4800);

  Building court;
  court.id = 2;
  court.footprint = {Polygon{ring({{40, -50}, {80, -50}, {80, -35}, {55, -35}, {55, -10}, {40, -10}}),
                             {ring({{45, -45}, {45, -40}, {50, -40}, {50, -45}})}}};
  setFlatFigures(court, 1.5, 21.5, 9500);

  Building house;
  house.id = 3;
  house.footprint = {Polygon{ring({{-50, 10}, {-35, 10}, {-35, 20}, {-50, 20}}), {}}};
  house.ground_z = 3.0;
  house.roof_z_min = 9.0;
  house.roof_z_50p = 11.0;
  house.roof_z_70p = 11.8;
  house.roof_z_max = 13.0;
  house.height = 10.0;
  house.height_70p = 8.8;
  house.footprint_area_m2 = 150.0;
  house.roof_area_m2 = 2 * 15.0 * std::sqrt(5.0 * 5.0 + 4.0 * 4.0);
  house.volume_m3 = 150.0 * 6.0 + 0.5 * 10.0 * 4.0 * 15.0;
  house.n_points = 2400;
  house.point_density_per_m2 = 16.0;
  house.roof_type = "slanted";
  const double slope = std::atan2(4.0, 5.0) * 180.0 / M_PI;
  for (double side : {-1.0, 1.0}) {
    RoofPlane plane;
    const Eigen::Vector3d normal = Eigen::Vector3d(0, side * 4.0, 5.0).normalized();
    plane.plane = Eigen::Vector4d(normal.x(), normal.y(), normal.z(), -(normal.y() * 15.0 + normal.z() * 13.0));
    plane.slope_deg = slope;
    plane.area_m2 = house.roof_area_m2 / 2;
    plane.points = 1200;
    house.roof_planes.push_back(plane);
  }
  house.lod12 = extrudeRectilinear(house.footprint, house.ground_z, house.roof_z_70p);
  house.lod22 = gableHouse(-50, 10, -35, 20, 3.0, 9.0, 13.0);

  // Quality figures: a surveyed, complete box; a court at the survey edge; a house from a cloud
  // without photos (no photo or survey figures).
  box.quality = {0.12, std::nan(""), "valid", "", 0.02, 0.93, 14, 0.62, true, "partial", "no LoD2.2 roof"};
  court.quality = {0.31, std::nan(""), "valid", "", 0.27, 0.88, 3, 0.3, false, "partial",
                   "outside the survey area; 27 % of the roof without points; no LoD2.2 roof"};
  house.quality = {1.05, 0.08, "valid", "valid", 0.0, 1.0, std::nullopt, std::nullopt, std::nullopt, "complete", ""};

  BuildingInventory inventory;
  for (Building* b : {&box, &court, &house}) {
    setCentroid(*b, georeference);
    inventory.buildings.push_back(std::move(*b));
  }
  return inventory;
}

}  // namespace aerial_lift::testing
