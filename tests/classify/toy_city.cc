#include "toy_city.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace aerial_lift::testing {
namespace {

constexpr std::uint8_t kBuilding = 1, kGround = 2, kCar = 3, kTree = 4;

double groundZ(double x, double y) { return 0.03 * x + 0.01 * y; }

struct Builder {
  Builder(std::uint64_t seed, bool with_colours) : rng(seed), colours(with_colours) {}
  PointChunk cloud;
  std::mt19937_64 rng;
  std::normal_distribution<double> noise{0.0, 0.03};
  std::uniform_real_distribution<double> unit{0.0, 1.0};
  bool colours;

  void add(double x, double y, double z, std::uint8_t c, Rgb8 colour) {
    cloud.positions.emplace_back(x + noise(rng), y + noise(rng), z + noise(rng));
    cloud.classes.push_back(c);
    if (colours) {
      for (std::uint8_t& v : colour) v = static_cast<std::uint8_t>(std::clamp(v + noise(rng) * 300.0, 0.0, 255.0));
      cloud.colors.push_back(colour);
    }
  }
  bool occupied(double x, double y, const std::vector<std::array<double, 4>>& boxes) const {
    for (const auto& b : boxes)
      if (x > b[0] && x < b[2] && y > b[1] && y < b[3]) return true;
    return false;
  }
};

}  // namespace

PointChunk toyCity(std::uint64_t seed, bool colours) {
  Builder b(seed, colours);
  std::uniform_real_distribution<double> place(5.0, 75.0);
  std::vector<std::array<double, 4>> buildings, cars;
  while (buildings.size() < 5) {  // 12-20 m wide boxes 6-15 m tall, apart from each other
    const double x = place(b.rng), y = place(b.rng), w = 12 + 8 * b.unit(b.rng), d = 12 + 8 * b.unit(b.rng);
    bool free = x + w < 80 && y + d < 80;
    for (const auto& o : buildings) free = free && (x > o[2] + 4 || x + w < o[0] - 4 || y > o[3] + 4 || y + d < o[1] - 4);
    if (free) buildings.push_back({x, y, x + w, y + d});
  }
  const double spacing = 0.4;
  for (const auto& box : buildings) {
    const double height = 6 + 9 * b.unit(b.rng), base = groundZ(box[0], box[1]);
    for (double x = box[0]; x <= box[2]; x += spacing)
      for (double y = box[1]; y <= box[3]; y += spacing) b.add(x, y, base + height, kBuilding, {150, 140, 140});
    const auto wall = [&](double x, double y) {  // from the ground up to the roof, sparser (seen obliquely)
      for (double z = groundZ(x, y); z < base + height; z += spacing * 2) b.add(x, y, z, kBuilding, {170, 160, 150});
    };
    for (double x = box[0]; x <= box[2]; x += spacing * 2) {
      wall(x, box[1]);
      wall(x, box[3]);
    }
    for (double y = box[1]; y <= box[3]; y += spacing * 2) {
      wall(box[0], y);
      wall(box[2], y);
    }
  }
  while (cars.size() < 12) {
    const double x = place(b.rng), y = place(b.rng);
    if (!b.occupied(x, y, buildings) && !b.occupied(x + 4.5, y + 2, buildings)) cars.push_back({x, y, x + 4.5, y + 1.8});
  }
  for (const auto& car : cars)
    for (double x = car[0]; x <= car[2]; x += spacing / 2)
      for (double y = car[1]; y <= car[3]; y += spacing / 2) b.add(x, y, groundZ(x, y) + 1.5, kCar, {200, 30, 30});
  std::vector<std::array<double, 4>> crowns;  // x, y, radius, crown centre height
  while (crowns.size() < 10) {
    const double x = place(b.rng), y = place(b.rng), r = 2.5 + 2 * b.unit(b.rng);
    if (!b.occupied(x, y, buildings) && !b.occupied(x, y, cars)) crowns.push_back({x, y, r, 4 + r + 3 * b.unit(b.rng)});
  }
  for (const auto& crown : crowns) {
    const int points = static_cast<int>(60 * crown[2] * crown[2]);
    for (int i = 0; i < points; ++i) {  // scattered through the crown's upper half, as leaves
      const double azimuth = 2 * M_PI * b.unit(b.rng), elevation = std::asin(b.unit(b.rng)), r = crown[2] * std::cbrt(b.unit(b.rng));
      b.add(crown[0] + r * std::cos(elevation) * std::cos(azimuth), crown[1] + r * std::cos(elevation) * std::sin(azimuth),
            groundZ(crown[0], crown[1]) + crown[3] + r * std::sin(elevation), kTree, {40, 120, 40});
    }
  }
  for (double x = 0; x <= 80; x += spacing)
    for (double y = 0; y <= 80; y += spacing)
      if (!b.occupied(x, y, buildings) && !b.occupied(x, y, cars)) b.add(x, y, groundZ(x, y), kGround, {110, 120, 80});
  return b.cloud;
}

}  // namespace aerial_lift::testing
