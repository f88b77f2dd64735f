#include "aerial_lift/synth/appearance.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "aerial_lift/synth/hash_random.h"
#include "aerial_lift/synth/procedural_noise.h"

namespace aerial_lift {
namespace {

using Rgb = Eigen::Vector3f;

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// 1 inside |x| < half_width, 0 outside, with soft edges of ±softness.
double band(double x, double half_width, double softness) {
  return 1.0 - smoothstep(half_width - softness, half_width + softness, std::abs(x));
}

// Periodic band: 1 where fmod(x, period) lies in [from, to], soft edges.
double periodicBand(double x, double period, double from, double to, double softness) {
  const double m = x - period * std::floor(x / period);
  return smoothstep(from - softness, from + softness, m) * (1.0 - smoothstep(to - softness, to + softness, m));
}

std::uint64_t textureKey(const City& city, std::uint64_t kind, std::uint64_t object) {
  return hashKey(city.seed, RandomStream::Texture, {kind, object});
}

Rgb mixRgb(const Rgb& a, const Rgb& b, double t) { return a + static_cast<float>(t) * (b - a); }

Rgb roadAlbedo(const City& city, const SurfacePoint& p) {
  const double d = city.texture_detail;
  const double x = p.position.x(), y = p.position.y();
  const double mottle = fractalNoise2(textureKey(city, 1, 0), x, y, 1.0 / (4 * d), 3);
  const double patches = fractalNoise2(textureKey(city, 1, 1), x, y, 1.0 / 40, 2);
  const float grey = static_cast<float>(0.21 + 0.045 * mottle + 0.035 * patches);
  const Rgb asphalt(grey * 0.98f, grey, grey * 1.03f);
  const GroundPoint& g = p.ground;
  if (g.to_junction <= 0) return asphalt;
  const double soft = std::max(0.12, 0.2 * d);
  const double zebra = std::max(1.6, 1.2 * d);  // stripe period
  double mark = band(std::abs(g.across) - (g.half_width - 0.6), 0.2, soft);  // edge lines
  if (g.to_junction > 6) mark = std::max(mark, band(g.across, 0.22, soft) * periodicBand(g.along, 9.0, 0.0, 4.5, soft));
  if (g.to_junction > 1.0 && g.to_junction < 5.0 && std::abs(g.across) < g.half_width - 0.9)
    mark = std::max(mark, smoothstep(1.0, 1.0 + soft, g.to_junction) * (1 - smoothstep(5.0 - soft, 5.0, g.to_junction)) *
                              periodicBand(g.across + 100.0, zebra, 0.0, zebra / 2, soft));
  return mixRgb(asphalt, Rgb(0.72f, 0.72f, 0.68f), mark);
}

// Square tiles of `size` metres in the street-grid frame, each with its own brightness.
double tileBrightness(const City& city, const Eigen::Vector2d& grid, double size, std::uint64_t kind) {
  const auto i = static_cast<std::int64_t>(std::floor(grid.x() / size));
  const auto j = static_cast<std::int64_t>(std::floor(grid.y() / size));
  return unitInterval(hashKey(city.seed, RandomStream::Texture,
                              {kind, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j)}));
}

Rgb pavementAlbedo(const City& city, const SurfacePoint& p) {
  const double d = city.texture_detail;
  const double tile = tileBrightness(city, p.ground.grid, std::max(3.0, 1.5 * d), 2);
  const double n = fractalNoise2(textureKey(city, 2, 0), p.position.x(), p.position.y(), 1.0 / (4 * d), 2);
  const float v = static_cast<float>(0.44 + 0.06 * (tile - 0.5) + 0.035 * n);
  return {v * 1.03f, v, v * 0.93f};
}

Rgb plazaAlbedo(const City& city, const SurfacePoint& p) {
  const double d = city.texture_detail;
  const double size = std::max(4.0, 2.0 * d);
  const auto i = static_cast<std::int64_t>(std::floor(p.ground.grid.x() / size));
  const auto j = static_cast<std::int64_t>(std::floor(p.ground.grid.y() / size));
  const bool dark = ((i + j) & 1) != 0;
  const double tile = tileBrightness(city, p.ground.grid, size, 3);
  const double n = fractalNoise2(textureKey(city, 3, 0), p.position.x(), p.position.y(), 1.0 / (4 * d), 2);
  const Rgb base = dark ? Rgb(0.40f, 0.37f, 0.34f) : Rgb(0.56f, 0.53f, 0.48f);
  return base * static_cast<float>(1.0 + 0.08 * (tile - 0.5) + 0.06 * n);
}

Rgb grassAlbedo(const City& city, const SurfacePoint& p) {
  const double d = city.texture_detail;
  const double x = p.position.x(), y = p.position.y();
  const double n = fractalNoise2(textureKey(city, 4, 0), x, y, 1.0 / (4 * d), 3);
  const double dry = smoothstep(0.1, 0.5, fractalNoise2(textureKey(city, 4, 1), x, y, 1.0 / 30, 2));
  const Rgb green = Rgb(0.11f, 0.22f, 0.07f) * static_cast<float>(1.0 + 0.3 * n);
  return mixRgb(green, Rgb(0.27f, 0.26f, 0.15f) * static_cast<float>(1.0 + 0.2 * n), 0.8 * dry);
}

Rgb roofAlbedo(const City& city, const SurfacePoint& p, const CityBuilding& b) {
  const double d = city.texture_detail;
  const double x = p.position.x(), y = p.position.y();
  const double gravel = fractalNoise2(textureKey(city, 5, b.id), x, y, 1.0 / (4 * d), 3);
  const double stains = fractalNoise2(textureKey(city, 6, b.id), x, y, 1.0 / 15, 2);
  Rgb albedo = b.roof_albedo * static_cast<float>(1.0 + 0.14 * gravel + 0.08 * stains);
  if (b.roof_shape == RoofShape::Flat) {
    // A parapet along the outline.
    const double edge = b.distanceToOutline(b.toLocal({x, y}));
    albedo = mixRgb(albedo, b.roof_albedo * 1.3f + Rgb::Constant(0.06f), 1.0 - smoothstep(0.6, 0.6 + 0.3 * d, edge));
  } else {
    // Tile courses along the slope.
    const double course = std::max(1.2, d);
    albedo *= static_cast<float>(1.0 - 0.06 * periodicBand(p.position.z(), course, 0.0, course / 2, course / 4));
  }
  return albedo;
}

Rgb wallAlbedo(const City& city, const SurfacePoint& p, const CityBuilding& b) {
  const double d = city.texture_detail;
  const Eigen::Vector2d local = b.toLocal(p.position.head<2>());
  const Eigen::Vector2d normal_local = Eigen::Rotation2Dd(-b.angle) * p.normal.head<2>();
  const double along = std::abs(normal_local.x()) > std::abs(normal_local.y()) ? local.y() : local.x();
  const double height = p.position.z() - b.ground_z;
  const double n = fractalNoise2(textureKey(city, 7, b.id), along, p.position.z(), 1.0 / (3 * d), 2);
  const Rgb facade = b.wall_albedo * static_cast<float>(1.0 + 0.06 * n);
  if (height < 0.8) return facade * 0.8f;  // plinth
  const double soft = std::max(0.1, 0.12 * d);
  const double window = periodicBand(height - 0.8, 3.2, 0.7, 2.3, soft) *
                        periodicBand(along + 0.37 * b.id, 3.4, 0.9, 2.5, soft);
  return mixRgb(facade, Rgb(0.10f, 0.13f, 0.18f), window);
}

}  // namespace

Rgb surfaceAlbedo(const City& city, const SurfacePoint& p) {
  const CityBuilding* building = city.building(p.building_id);
  Rgb albedo = Rgb::Zero();
  switch (p.surface) {
    case SurfaceKind::Road:
      albedo = roadAlbedo(city, p);
      break;
    case SurfaceKind::Pavement:
      albedo = pavementAlbedo(city, p);
      break;
    case SurfaceKind::Plaza:
      albedo = plazaAlbedo(city, p);
      break;
    case SurfaceKind::Grass:
    case SurfaceKind::Ground:
      albedo = grassAlbedo(city, p);
      break;
    case SurfaceKind::Roof:
      albedo = building ? roofAlbedo(city, p, *building) : Rgb::Constant(0.5f);
      break;
    case SurfaceKind::Wall:
      albedo = building ? wallAlbedo(city, p, *building) : Rgb::Constant(0.5f);
      break;
    case SurfaceKind::RoofStructure: {
      const double n = fractalNoise3(textureKey(city, 8, p.building_id * 64u + p.part), p.position.x(), p.position.y(),
                                     p.position.z(), 1.0 / (3 * city.texture_detail), 2);
      const double tone = unitInterval(textureKey(city, 9, p.building_id * 64u + p.part));
      albedo = Rgb::Constant(static_cast<float>(0.52 + 0.2 * tone)) * static_cast<float>(1.0 + 0.08 * n);
      if (p.normal.z() < 0.5) albedo *= 0.85f;
      break;
    }
    case SurfaceKind::TreeCrown: {
      const Rgb base = p.part >= 1 && p.part <= city.trees.size() ? city.trees[p.part - 1].albedo : Rgb(0.1f, 0.22f, 0.07f);
      const double n = fractalNoise3(textureKey(city, 10, p.part), p.position.x(), p.position.y(), p.position.z(),
                                     1.0 / (4 * city.texture_detail), 3);
      albedo = base * static_cast<float>(1.0 + 0.4 * n);
      break;
    }
    case SurfaceKind::TreeTrunk:
      albedo = Rgb(0.24f, 0.17f, 0.11f);
      break;
    case SurfaceKind::CarBody:
      albedo = p.part >= 1 && p.part <= city.cars.size() ? city.cars[p.part - 1].color : Rgb::Constant(0.5f);
      break;
    case SurfaceKind::CarWindow:
      albedo = Rgb(0.06f, 0.07f, 0.09f);
      break;
    case SurfaceKind::None:
      albedo = Rgb::Zero();
      break;
  }
  return albedo.cwiseMax(0.0f).cwiseMin(1.0f);
}

Rgb shadePoint(const Rgb& albedo, const Eigen::Vector3d& normal, const Eigen::Vector3d& sun_direction, bool sunlit) {
  static const Rgb kSun(1.25f, 1.21f, 1.12f);
  static const Rgb kSky(0.27f, 0.30f, 0.36f);
  const double facing = std::max(0.0, normal.dot(sun_direction));
  const double sky = 0.6 + 0.4 * normal.z();  // more sky reaches surfaces facing up
  const Rgb light = (sunlit ? static_cast<float>(facing) : 0.0f) * kSun + static_cast<float>(sky) * kSky;
  return albedo.cwiseProduct(light);
}

Rgb skyRadiance() { return {0.55f, 0.68f, 0.85f}; }

std::uint8_t toSrgb8(float linear) {
  const double x = std::clamp(static_cast<double>(linear), 0.0, 1.0);
  const double s = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(s * 255.0));
}

}  // namespace aerial_lift
