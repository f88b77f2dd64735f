#include "sampled_buildings.h"

#include <algorithm>
#include <cmath>

namespace aerial_lift::testing {

SampledScene::SampledScene(const SamplingOptions& options) : options_(options), random_(options.seed) {}

double SampledScene::jitter() { return std::uniform_real_distribution<double>(-0.4, 0.4)(random_); }

void SampledScene::add(const Eigen::Vector3d& position, Eigen::Vector3d normal, std::uint8_t class_id, std::uint32_t id) {
  std::normal_distribution<double> noise(0.0, 1.0);
  Eigen::Vector3d p = position;
  if (options_.noise_m > 0) p += options_.noise_m * Eigen::Vector3d(noise(random_), noise(random_), noise(random_));
  if (options_.normal_noise > 0)
    normal += options_.normal_noise * Eigen::Vector3d(noise(random_), noise(random_), noise(random_));
  points_.positions.push_back(p);
  points_.normals.push_back(normal.normalized().cast<float>());
  points_.classes.push_back(class_id);
  points_.building_ids.push_back(id);
  if (class_id == 1 && options_.outlier_fraction > 0 &&
      std::uniform_real_distribution<double>(0, 1)(random_) < options_.outlier_fraction) {
    Eigen::Vector3d direction(noise(random_), noise(random_), noise(random_));
    const double distance = std::uniform_real_distribution<double>(1.0, 8.0)(random_);
    points_.positions.push_back(p + distance * direction.normalized());
    points_.normals.push_back(Eigen::Vector3d(noise(random_), noise(random_), noise(random_)).normalized().cast<float>());
    points_.classes.push_back(class_id);
    points_.building_ids.push_back(id);
  }
}

void SampledScene::addBuilding(std::uint32_t id, Polygon footprint, double ground_z, const RoofFunction& roof) {
  orient(footprint);
  const double s = options_.spacing;
  Eigen::Vector2d lo = footprint.outer.points.front(), hi = lo;
  for (const Eigen::Vector2d& p : footprint.outer.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (double y = lo.y() + s / 2; y < hi.y(); y += s)
    for (double x = lo.x() + s / 2; x < hi.x(); x += s) {
      const Eigen::Vector2d xy(x + jitter() * s, y + jitter() * s);
      if (!contains(footprint, xy)) continue;
      const double h = 1e-3;
      const double gx = (roof(xy + Eigen::Vector2d(h, 0)) - roof(xy - Eigen::Vector2d(h, 0))) / (2 * h);
      const double gy = (roof(xy + Eigen::Vector2d(0, h)) - roof(xy - Eigen::Vector2d(0, h))) / (2 * h);
      add({xy.x(), xy.y(), roof(xy)}, Eigen::Vector3d(-gx, -gy, 1.0), 1, id);
    }
  auto walls = [&](const Ring& ring) {
    const std::size_t n = ring.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d a = ring.points[i], b = ring.points[(i + 1) % n];
      const Eigen::Vector2d along = b - a;
      const Eigen::Vector3d outward(along.y(), -along.x(), 0.0);  // right of a -> b
      const int steps = std::max(1, static_cast<int>(std::ceil(along.norm() / s)));
      for (int k = 0; k < steps; ++k) {
        const double t = std::clamp((k + 0.5 + jitter()) / steps, 0.0, 1.0);
        const Eigen::Vector2d xy = a + t * along;
        // Just inside the roof edge, so that the wall reaches the roof height there.
        const double top = roof(xy + 1e-3 * Eigen::Vector2d(-outward.y(), outward.x()).normalized());
        for (double z = ground_z + s / 2; z < top; z += s) add({xy.x(), xy.y(), z + jitter() * s}, outward, 1, id);
      }
    }
  };
  walls(footprint.outer);
  for (const Ring& hole : footprint.holes) walls(hole);
  buildings_.push_back(std::move(footprint));
}

void SampledScene::addGround(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double z) {
  const double s = options_.spacing;
  for (double y = min.y() + s / 2; y < max.y(); y += s)
    for (double x = min.x() + s / 2; x < max.x(); x += s) {
      const Eigen::Vector2d xy(x + jitter() * s, y + jitter() * s);
      if (contains(buildings_, xy)) continue;
      add({xy.x(), xy.y(), z}, Eigen::Vector3d::UnitZ(), 2, 0);
    }
}

Polygon rectangle(double x0, double y0, double x1, double y1) {
  Polygon polygon;
  polygon.outer.points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  return polygon;
}

Polygon rotatedRectangle(const Eigen::Vector2d& centre, double width, double depth, double angle) {
  const Eigen::Vector2d u(std::cos(angle), std::sin(angle)), v(-std::sin(angle), std::cos(angle));
  Polygon polygon;
  for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
    polygon.outer.points.push_back(centre + a * width / 2 * u + b * depth / 2 * v);
  return polygon;
}

RoofFunction flatRoof(double z) {
  return [z](const Eigen::Vector2d&) { return z; };
}

RoofFunction gableRoof(double ridge_y, double half_span, double eave_z, double ridge_z) {
  return [=](const Eigen::Vector2d& p) {
    return eave_z + (ridge_z - eave_z) * std::max(0.0, 1.0 - std::abs(p.y() - ridge_y) / half_span);
  };
}

RoofFunction hipRoof(double x0, double y0, double x1, double y1, double eave_z, double ridge_z) {
  const double half_span = (y1 - y0) / 2;
  const double slope = (ridge_z - eave_z) / half_span;
  return [=](const Eigen::Vector2d& p) {
    const double across = half_span - std::abs(p.y() - (y0 + y1) / 2);
    const double along = (x1 - x0) / 2 - std::abs(p.x() - (x0 + x1) / 2);
    return eave_z + slope * std::max(0.0, std::min(across, along));
  };
}

}  // namespace aerial_lift::testing
