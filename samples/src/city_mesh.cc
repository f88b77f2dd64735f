#include "aerial_lift/synth/city_mesh.h"

#include <cmath>
#include <map>

#include "aerial_lift/synth/hash_random.h"
#include "aerial_lift/synth/procedural_noise.h"

namespace aerial_lift {
namespace {

using Vec3 = Eigen::Vector3d;

// Unit icosphere (icosahedron subdivided `levels` times), shared by every tree crown.
struct Icosphere {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> faces;
};

Icosphere makeIcosphere(int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Icosphere s;
  s.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& v : s.vertices) v.normalize();
  s.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      s.vertices.push_back((s.vertices[a] + s.vertices[b]).normalized());
      const int index = static_cast<int>(s.vertices.size()) - 1;
      midpoints[key] = index;
      return index;
    };
    std::vector<std::array<int, 3>> faces;
    for (const auto& f : s.faces) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      faces.push_back({f[0], ab, ca});
      faces.push_back({f[1], bc, ab});
      faces.push_back({f[2], ca, bc});
      faces.push_back({ab, bc, ca});
    }
    s.faces = std::move(faces);
  }
  return s;
}

// An oriented box standing on z0: `heading` is the direction of its first half extent.
void addBox(TriangleMesh& mesh, const Eigen::Vector2d& centre, double heading, double half_length,
            double half_width, double z0, double z1, const TriangleTag& sides, const TriangleTag& top) {
  const Eigen::Vector2d along(std::cos(heading), std::sin(heading)), across(-along.y(), along.x());
  std::array<Eigen::Vector2d, 4> corners{centre - half_length * along - half_width * across,
                                         centre + half_length * along - half_width * across,
                                         centre + half_length * along + half_width * across,
                                         centre - half_length * along + half_width * across};
  for (int k = 0; k < 4; ++k) {
    const auto& p = corners[k];
    const auto& q = corners[(k + 1) % 4];
    mesh.addQuad({p.x(), p.y(), z0}, {q.x(), q.y(), z0}, {q.x(), q.y(), z1}, {p.x(), p.y(), z1}, sides);
  }
  mesh.addQuad({corners[0].x(), corners[0].y(), z1}, {corners[1].x(), corners[1].y(), z1},
               {corners[2].x(), corners[2].y(), z1}, {corners[3].x(), corners[3].y(), z1}, top);
}

void addBuilding(TriangleMesh& mesh, const CityBuilding& b) {
  const auto id = static_cast<std::uint16_t>(b.id);
  const TriangleTag roof{synth_class::kBuilding, SurfaceKind::Roof, id, 0};
  const TriangleTag wall{synth_class::kBuilding, SurfaceKind::Wall, id, 0};
  auto at = [&](double x, double y, double z) {
    const Eigen::Vector2d w = b.toWorld({x, y});
    return Vec3(w.x(), w.y(), z);
  };
  auto corner = [&](int i, int j, double z) { return at(b.xs[i], b.ys[j], z); };
  for (int j = 0; j < b.ny(); ++j)
    for (int i = 0; i < b.nx(); ++i) {
      if (!b.cellInside(i, j)) continue;
      const double top = b.cellRoofZ(i, j);
      if (b.roof_shape == RoofShape::Flat)
        mesh.addQuad(corner(i, j, top), corner(i + 1, j, top), corner(i + 1, j + 1, top), corner(i, j + 1, top), roof);
      // Sides: (neighbour cell, the side's two corners in counter-clockwise order).
      const std::array<std::array<int, 6>, 4> sides{{{i, j - 1, i, j, i + 1, j},
                                                     {i + 1, j, i + 1, j, i + 1, j + 1},
                                                     {i, j + 1, i + 1, j + 1, i, j + 1},
                                                     {i - 1, j, i, j + 1, i, j}}};
      for (const auto& s : sides) {
        double bottom = b.base_z;
        if (b.cellInside(s[0], s[1])) {
          bottom = b.cellRoofZ(s[0], s[1]);
          if (bottom >= top) continue;
        }
        mesh.addQuad(corner(s[2], s[3], bottom), corner(s[4], s[5], bottom), corner(s[4], s[5], top),
                     corner(s[2], s[3], top), wall);
      }
    }
  if (b.roof_shape != RoofShape::Flat) {
    // Pitched roof over the single cell; (a, c) are the coordinates along and across the ridge.
    const double e = b.roof_z.front(), r = b.ridge_z;
    const bool ax = b.ridge_along_x;
    const double a0 = ax ? b.xs[0] : b.ys[0], a1 = ax ? b.xs[1] : b.ys[1];
    const double c0 = ax ? b.ys[0] : b.xs[0], c1 = ax ? b.ys[1] : b.xs[1];
    const double cm = (c0 + c1) / 2;
    auto p = [&](double a, double c, double z) { return ax ? at(a, c, z) : at(c, a, z); };
    if (b.roof_shape == RoofShape::Gable) {
      mesh.addQuad(p(a0, c0, e), p(a1, c0, e), p(a1, cm, r), p(a0, cm, r), roof);
      mesh.addQuad(p(a1, c1, e), p(a0, c1, e), p(a0, cm, r), p(a1, cm, r), roof);
      mesh.addTriangle(p(a0, c1, e), p(a0, c0, e), p(a0, cm, r), wall);
      mesh.addTriangle(p(a1, c0, e), p(a1, c1, e), p(a1, cm, r), wall);
    } else {
      const double inset = std::min((c1 - c0) / 2, (a1 - a0) / 2);
      const double r0 = a0 + inset, r1 = a1 - inset;
      mesh.addQuad(p(a0, c0, e), p(a1, c0, e), p(r1, cm, r), p(r0, cm, r), roof);
      mesh.addQuad(p(a1, c1, e), p(a0, c1, e), p(r0, cm, r), p(r1, cm, r), roof);
      mesh.addTriangle(p(a0, c1, e), p(a0, c0, e), p(r0, cm, r), roof);
      mesh.addTriangle(p(a1, c0, e), p(a1, c1, e), p(r1, cm, r), roof);
    }
  }
  for (std::size_t k = 0; k < b.structures.size(); ++k) {
    const RooftopStructure& s = b.structures[k];
    const TriangleTag tag{synth_class::kBuilding, SurfaceKind::RoofStructure, id, static_cast<std::uint32_t>(k + 1)};
    addBox(mesh, b.toWorld(s.center), b.angle, s.half_size.x(), s.half_size.y(), s.base_z, s.top_z, tag, tag);
  }
}

void addTree(TriangleMesh& mesh, const Tree& tree, const Icosphere& sphere, std::uint64_t seed) {
  const TriangleTag crown{synth_class::kTree, SurfaceKind::TreeCrown, 0, tree.id};
  const TriangleTag trunk{synth_class::kTree, SurfaceKind::TreeTrunk, 0, tree.id};
  const std::uint64_t key = hashKey(seed, RandomStream::City, {400, tree.id});
  const Vec3 centre(tree.position.x(), tree.position.y(), tree.crown_center_z);
  std::vector<Vec3> points;
  points.reserve(sphere.vertices.size());
  for (const Vec3& v : sphere.vertices) {
    const double bump = 1.0 + 0.12 * valueNoise3(key, 1.7 * v.x(), 1.7 * v.y(), 1.7 * v.z());
    points.push_back(centre + bump * v.cwiseProduct(tree.crown_radii));
  }
  for (const auto& f : sphere.faces) mesh.addTriangle(points[f[0]], points[f[1]], points[f[2]], crown);
  constexpr int kSides = 8;
  const double z0 = tree.ground_z - 0.3, z1 = tree.crown_center_z;
  for (int k = 0; k < kSides; ++k) {
    const double a = 2 * M_PI * k / kSides, b = 2 * M_PI * (k + 1) / kSides;
    const Vec3 p(tree.position.x() + tree.trunk_radius * std::cos(a), tree.position.y() + tree.trunk_radius * std::sin(a), 0);
    const Vec3 q(tree.position.x() + tree.trunk_radius * std::cos(b), tree.position.y() + tree.trunk_radius * std::sin(b), 0);
    mesh.addQuad({p.x(), p.y(), z0}, {q.x(), q.y(), z0}, {q.x(), q.y(), z1}, {p.x(), p.y(), z1}, trunk);
  }
}

void addCar(TriangleMesh& mesh, const Car& car) {
  const TriangleTag body{synth_class::kCar, SurfaceKind::CarBody, 0, car.id};
  const TriangleTag window{synth_class::kCar, SurfaceKind::CarWindow, 0, car.id};
  const double z0 = car.ground_z - 0.05, z1 = car.ground_z + car.body_height;
  addBox(mesh, car.center, car.heading, car.length / 2, car.width / 2, z0, z1, body, body);
  const Eigen::Vector2d along(std::cos(car.heading), std::sin(car.heading));
  const Eigen::Vector2d cabin_centre = car.center - 0.05 * car.length * along;
  addBox(mesh, cabin_centre, car.heading, car.cabin_length / 2, car.width * 0.44, z1, z1 + car.cabin_height, window, body);
}

}  // namespace

void TriangleMesh::addTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                               const TriangleTag& tag) {
  const auto first = static_cast<std::uint32_t>(vertices.size());
  vertices.push_back(a.cast<float>());
  vertices.push_back(b.cast<float>());
  vertices.push_back(c.cast<float>());
  triangles.push_back({first, first + 1, first + 2});
  tags.push_back(tag);
}

void TriangleMesh::addQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                           const Eigen::Vector3d& d, const TriangleTag& tag) {
  addTriangle(a, b, c, tag);
  addTriangle(a, c, d, tag);
}

TriangleMesh buildCityMesh(const City& city) {
  TriangleMesh mesh;
  const double h = city.terrain.half_extent;
  auto ground = [&](double x, double y) { return Vec3(x, y, city.terrain.height(x, y)); };
  mesh.addQuad(ground(-h, -h), ground(h, -h), ground(h, h), ground(-h, h),
               {synth_class::kGround, SurfaceKind::Ground, 0, 0});
  for (const CityBuilding& b : city.buildings) addBuilding(mesh, b);
  const Icosphere sphere = makeIcosphere(2);
  for (const Tree& t : city.trees) addTree(mesh, t, sphere, city.seed);
  for (const Car& c : city.cars) addCar(mesh, c);
  return mesh;
}

}  // namespace aerial_lift
