#include "aerial_lift/synth/city_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "aerial_lift/synth/hash_random.h"

namespace aerial_lift {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kSetback = 2.0;           // between a pavement and what a block holds
constexpr std::uint32_t kMaxBuildings = 65535;

// An axis-aligned rectangle of the street-grid frame.
struct Lot {
  Eigen::Vector2d min, max;
  Eigen::Vector2d size() const { return max - min; }
  Eigen::Vector2d center() const { return 0.5 * (min + max); }
  bool valid() const { return (max - min).minCoeff() > 4.0; }
};

enum class BlockKind { Large, Terrace, Houses, Park, Plaza };

Eigen::Vector3f greyish(KeyedRandom& rng, double low, double high) {
  const float v = static_cast<float>(rng.uniform(low, high));
  return {v * static_cast<float>(rng.uniform(0.97, 1.02)), v,
          v * static_cast<float>(rng.uniform(0.98, 1.06))};
}

Eigen::Vector3f pick(KeyedRandom& rng, std::initializer_list<std::array<float, 3>> palette) {
  const int k = rng.uniformInt(0, static_cast<int>(palette.size()) - 1);
  const auto& c = *(palette.begin() + k);
  const float jitter = static_cast<float>(rng.uniform(0.9, 1.1));
  return Eigen::Vector3f(c[0], c[1], c[2]) * jitter;
}

Eigen::Vector3f facadeColour(KeyedRandom& rng) {
  return pick(rng, {{0.62f, 0.56f, 0.46f}, {0.70f, 0.69f, 0.66f}, {0.46f, 0.46f, 0.47f},
                    {0.47f, 0.25f, 0.17f}, {0.55f, 0.60f, 0.64f}, {0.72f, 0.66f, 0.52f}});
}

Eigen::Vector3f flatRoofColour(KeyedRandom& rng, bool grey) {
  if (grey) return greyish(rng, 0.18, 0.28);  // the albedo range of the asphalt
  return pick(rng, {{0.62f, 0.61f, 0.58f}, {0.72f, 0.72f, 0.70f}, {0.52f, 0.45f, 0.38f},
                    {0.45f, 0.50f, 0.55f}, {0.58f, 0.52f, 0.44f}});
}

Eigen::Vector3f pitchedRoofColour(KeyedRandom& rng) {
  return pick(rng, {{0.50f, 0.22f, 0.12f}, {0.40f, 0.16f, 0.12f}, {0.36f, 0.24f, 0.16f},
                    {0.24f, 0.24f, 0.27f}, {0.55f, 0.33f, 0.20f}});
}

class CityBuilder {
 public:
  CityBuilder(const SynthPreset& preset, std::uint64_t seed) : preset_(preset), seed_(seed) {}

  City build() {
    city_.preset = preset_.name;
    city_.seed = seed_;
    city_.texture_detail = std::max(0.5, 2.5 * preset_.nadirGsd());
    KeyedRandom rng(hashKey(seed_, RandomStream::City, {0}));
    const double slope_direction = rng.uniform(0, 2 * M_PI);
    city_.terrain.slope_x = preset_.terrain_slope * std::cos(slope_direction);
    city_.terrain.slope_y = preset_.terrain_slope * std::sin(slope_direction);
    city_.sun.azimuth_deg = rng.uniform(115, 160);
    city_.sun.elevation_deg = rng.uniform(46, 54);
    const Eigen::Vector2d half = preset_.surveyHalfExtent();
    city_.survey_min = -half;
    city_.survey_max = half;

    StreetGrid& streets = city_.streets;
    streets.angle = rng.uniform(12, 33) * kDegree;
    streets.origin = Eigen::Vector2d(rng.uniform(-4, 4), rng.uniform(-4, 4));
    streets.pavement_width = 3.0;
    // Oblique views reach about 2.1 altitudes beyond their station; the grid reaches further.
    reach_ = half.norm() + 3.0 * preset_.altitude;
    // The central block holds a large building whose roof fills 10–30 % of a nadir view.
    const double central_u = preset_.central_block * rng.uniform(0.95, 1.05);
    const double central_v = preset_.central_block * rng.uniform(0.95, 1.05);
    layOutRoads(1, central_u, streets.road_u, streets.road_u_width);
    layOutRoads(2, central_v, streets.road_v, streets.road_v_width);
    const int nu = static_cast<int>(streets.road_u.size()), nv = static_cast<int>(streets.road_v.size());
    streets.block_surface.assign(static_cast<std::size_t>((nu + 1) * (nv + 1)), SurfaceKind::Grass);

    for (int j = 1; j < nv; ++j)
      for (int i = 1; i < nu; ++i) fillBlock(i, j);
    plantStreetTrees();
    placeCars();
    return std::move(city_);
  }

 private:
  // Road centre lines along one grid axis: a central block of `central_span` around 0, then blocks
  // of 55–100 m outwards until `reach_`; every third road is an arterial.
  void layOutRoads(std::uint64_t axis, double central_span, std::vector<double>& centres,
                   std::vector<double>& widths) {
    std::vector<std::pair<double, double>> roads;
    for (int side : {1, -1}) {
      KeyedRandom rng(hashKey(seed_, RandomStream::City, {10 + axis, static_cast<std::uint64_t>(side + 2)}));
      int k = 0;
      auto width = [&] { return (k++ % 3 == 0) ? rng.uniform(15, 18) : rng.uniform(10, 13); };
      double w = width();
      double c = central_span / 2 + w / 2;
      roads.push_back({side * c, w});
      while (c < reach_) {
        const double block = rng.uniform(55, 100);
        const double next = width();
        c += w / 2 + block + next / 2;
        w = next;
        roads.push_back({side * c, w});
      }
    }
    std::sort(roads.begin(), roads.end());
    for (const auto& [c, w] : roads) centres.push_back(c), widths.push_back(w);
  }

  double terrainAt(const Eigen::Vector2d& grid) const {
    const Eigen::Vector2d enu = city_.streets.toEnu(grid);
    return city_.terrain.height(enu.x(), enu.y());
  }

  bool inSurvey(const Eigen::Vector2d& grid, double margin) const {
    const Eigen::Vector2d enu = city_.streets.toEnu(grid);
    return (enu.array() >= (city_.survey_min.array() - margin)).all() &&
           (enu.array() <= (city_.survey_max.array() + margin)).all();
  }

  // Blocks and what they hold ------------------------------------------------------------------

  void fillBlock(int i, int j) {
    const StreetGrid& s = city_.streets;
    const double inset = s.pavement_width + kSetback;
    Lot lot{{s.road_u[i - 1] + s.road_u_width[i - 1] / 2 + inset, s.road_v[j - 1] + s.road_v_width[j - 1] / 2 + inset},
            {s.road_u[i] - s.road_u_width[i] / 2 - inset, s.road_v[j] - s.road_v_width[j] / 2 - inset}};
    if (!lot.valid()) return;
    KeyedRandom rng(hashKey(seed_, RandomStream::City, {100, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j)}));
    const bool central = lot.min.x() < 0 && lot.max.x() > 0 && lot.min.y() < 0 && lot.max.y() > 0;
    const bool core = inSurvey(lot.center(), 20.0);
    BlockKind kind;
    if (central) {
      kind = BlockKind::Large;
    } else {
      const double r = rng.uniform();
      kind = core ? (r < 0.50 ? BlockKind::Large : r < 0.70 ? BlockKind::Terrace : r < 0.82 ? BlockKind::Houses
                                                   : r < 0.93 ? BlockKind::Plaza : BlockKind::Park)
                  : (r < 0.20 ? BlockKind::Large : r < 0.50 ? BlockKind::Terrace : r < 0.80 ? BlockKind::Houses
                                                   : r < 0.90 ? BlockKind::Plaza : BlockKind::Park);
    }
    SurfaceKind surface = SurfaceKind::Grass;
    block_buildings_.clear();
    block_trees_.clear();
    switch (kind) {
      case BlockKind::Large:
        surface = rng.bernoulli(0.3) ? SurfaceKind::Plaza : SurfaceKind::Grass;
        fillLarge(rng, lot, central);
        break;
      case BlockKind::Terrace:
        fillTerrace(rng, lot);
        break;
      case BlockKind::Houses:
        fillHouses(rng, lot);
        break;
      case BlockKind::Park:
        fillPark(rng, lot);
        break;
      case BlockKind::Plaza:
        surface = SurfaceKind::Plaza;
        fillPlaza(rng, lot);
        break;
    }
    city_.streets.block_surface[static_cast<std::size_t>(j * (static_cast<int>(s.road_u.size()) + 1) + i)] = surface;
  }

  void fillLarge(KeyedRandom& rng, const Lot& lot, bool central) {
    const double margin = rng.uniform(2, 5);
    Eigen::Vector2d size = (lot.size().array() - 2 * margin).min(74.0).matrix();
    if (size.minCoeff() < 20) return;
    const int quarter_turns = rng.uniformInt(0, 3);
    if (quarter_turns % 2) std::swap(size.x(), size.y());
    const double a = size.x() / 2, b = size.y() / 2;
    const double wing = std::min(std::max(14.0, rng.uniform(0.3, 0.42) * 2 * std::min(a, b)), std::min(a, b) * 0.8);
    std::vector<double> xs{-a, a}, ys{-b, b};
    std::vector<std::uint8_t> inside{1};
    const double r = rng.uniform();
    const bool room_for_opening = 2 * std::min(a, b) >= 2 * wing + 12;
    if (r < 0.25 || (!room_for_opening && r >= 0.5)) {
      // rectangle
    } else if (r < 0.5) {
      xs = {-a, -a + wing, a}, ys = {-b, -b + wing, b}, inside = {1, 1, 1, 0};
    } else if (r < 0.72) {
      xs = {-a, -a + wing, a - wing, a}, ys = {-b, -b + wing, b}, inside = {1, 1, 1, 1, 0, 1};
    } else {
      xs = {-a, -a + wing, a - wing, a}, ys = {-b, -b + wing, b - wing, b}, inside = {1, 1, 1, 1, 0, 1, 1, 1, 1};
    }
    const double top = preset_.max_building_height - 4;
    const double base_height = rng.uniform(central ? 18 : 12, std::min(central ? 40.0 : 34.0, top));
    std::vector<double> heights(inside.size(), base_height);
    if (inside.size() > 1 && rng.bernoulli(0.3)) {
      // Stepped: one wing rises above the rest.
      const int cell = rng.uniformInt(0, static_cast<int>(inside.size()) - 1);
      if (inside[static_cast<std::size_t>(cell)])
        heights[static_cast<std::size_t>(cell)] = std::min(top, base_height + rng.uniform(6, 18));
    }
    CityBuilding building = makeBuilding(lot.center(), quarter_turns, xs, ys, inside, heights);
    building.grey_roof = central || rng.bernoulli(0.65);
    building.roof_albedo = flatRoofColour(rng, building.grey_roof);
    building.wall_albedo = facadeColour(rng);
    addRooftopStructures(rng, building, rng.bernoulli(0.15) ? 0 : rng.uniformInt(1, 4));
    addBuilding(std::move(building));
    plantTrees(rng, lot, rng.uniformInt(2, 7), 2.0, 3.8);
  }

  void fillTerrace(KeyedRandom& rng, const Lot& lot) {
    const bool along_u = lot.size().x() >= lot.size().y();
    const double length = along_u ? lot.size().x() : lot.size().y();
    const double width = along_u ? lot.size().y() : lot.size().x();
    const int rows = width >= 2 * 16 + 10 && rng.bernoulli(0.6) ? 2 : 1;
    for (int row = 0; row < rows; ++row) {
      const double depth = std::min(rng.uniform(11, 16), width / 2 - 1);
      if (depth < 8) continue;
      const int count = std::max(2, static_cast<int>(std::lround(length / rng.uniform(14, 22))));
      std::vector<double> cuts{0};
      double total = 0;
      std::vector<double> shares;
      for (int k = 0; k < count; ++k) shares.push_back(rng.uniform(0.7, 1.3)), total += shares.back();
      for (double share : shares) cuts.push_back(cuts.back() + length * share / total);
      // Row `row` lies along the low (0) or high (1) side of the lot, across its short axis.
      const double offset = row == 0 ? depth / 2 : width - depth / 2;
      for (int k = 0; k < count; ++k) {
        const double from = cuts[k], to = cuts[k + 1];
        const double mid = (from + to) / 2;
        const Eigen::Vector2d centre =
            along_u ? Eigen::Vector2d(lot.min.x() + mid, lot.min.y() + offset)
                    : Eigen::Vector2d(lot.min.x() + offset, lot.min.y() + mid);
        const double half_along = (to - from) / 2, half_across = depth / 2;
        const double hx = along_u ? half_along : half_across, hy = along_u ? half_across : half_along;
        const bool gable = rng.bernoulli(0.5);
        const double top = preset_.max_building_height - 6;
        const double eave = rng.uniform(6, gable ? std::min(18.0, top) : std::min(24.0, top));
        CityBuilding building = makeBuilding(centre, 0, {-hx, hx}, {-hy, hy}, {1}, {eave});
        building.wall_albedo = facadeColour(rng);
        if (gable) {
          building.ridge_along_x = along_u;
          setPitchedRoof(building, RoofShape::Gable, rng.uniform(25, 38) * kDegree);
          building.roof_albedo = pitchedRoofColour(rng);
        } else {
          building.grey_roof = rng.bernoulli(0.35);
          building.roof_albedo = flatRoofColour(rng, building.grey_roof);
          addRooftopStructures(rng, building, rng.uniformInt(0, 1));
        }
        addBuilding(std::move(building));
      }
    }
    plantTrees(rng, lot, rng.uniformInt(2, 6), 1.8, 3.5);
  }

  void fillHouses(KeyedRandom& rng, const Lot& lot) {
    const int pu = std::max(1, static_cast<int>(std::lround(lot.size().x() / rng.uniform(22, 30))));
    const int pv = std::max(1, static_cast<int>(std::lround(lot.size().y() / rng.uniform(22, 30))));
    const Eigen::Vector2d parcel(lot.size().x() / pu, lot.size().y() / pv);
    for (int b = 0; b < pv; ++b)
      for (int a = 0; a < pu; ++a) {
        const Lot plot{lot.min + Eigen::Vector2d(a * parcel.x(), b * parcel.y()),
                       lot.min + Eigen::Vector2d((a + 1) * parcel.x(), (b + 1) * parcel.y())};
        if (!rng.bernoulli(0.85) || plot.size().minCoeff() < 13) continue;
        const double w = rng.uniform(8, std::min(16.0, plot.size().x() - 5));
        const double d = rng.uniform(8, std::min(14.0, plot.size().y() - 5));
        const Eigen::Vector2d slack = plot.size() - Eigen::Vector2d(w, d);
        const Eigen::Vector2d centre = plot.center() + Eigen::Vector2d(rng.uniform(-0.4, 0.4) * slack.x(),
                                                                       rng.uniform(-0.4, 0.4) * slack.y());
        const double eave = rng.uniform(4.0, 8.5);
        CityBuilding building = makeBuilding(centre, 0, {-w / 2, w / 2}, {-d / 2, d / 2}, {1}, {eave});
        building.wall_albedo = facadeColour(rng);
        const double r = rng.uniform();
        if (r < 0.75) {
          building.ridge_along_x = w >= d;
          setPitchedRoof(building, r < 0.45 ? RoofShape::Gable : RoofShape::Hip, rng.uniform(25, 40) * kDegree);
          building.roof_albedo = pitchedRoofColour(rng);
        } else {
          building.grey_roof = rng.bernoulli(0.3);
          building.roof_albedo = flatRoofColour(rng, building.grey_roof);
        }
        addBuilding(std::move(building));
        plantTrees(rng, plot, rng.uniformInt(0, 2), 1.6, 3.2);
      }
  }

  void fillPark(KeyedRandom& rng, const Lot& lot) {
    if (rng.bernoulli(0.4)) {
      const double w = rng.uniform(8, 12), d = rng.uniform(6, 10);
      CityBuilding pavilion = makeBuilding(lot.center(), 0, {-w / 2, w / 2}, {-d / 2, d / 2}, {1}, {rng.uniform(4.0, 5.5)});
      pavilion.roof_albedo = flatRoofColour(rng, false);
      pavilion.wall_albedo = facadeColour(rng);
      addBuilding(std::move(pavilion));
    }
    plantTrees(rng, lot, rng.uniformInt(6, 16), 2.2, 4.5);
  }

  void fillPlaza(KeyedRandom& rng, const Lot& lot) {
    const Eigen::Vector2d room = lot.size() * 0.55;
    const double w = std::clamp(rng.uniform(20, 40), 10.0, room.x()), d = std::clamp(rng.uniform(18, 34), 10.0, room.y());
    if (room.minCoeff() >= 10) {
      const double top = preset_.max_building_height - 4;
      CityBuilding building = makeBuilding(lot.center(), rng.uniformInt(0, 1), {-w / 2, w / 2}, {-d / 2, d / 2}, {1},
                                       {rng.uniform(8, std::min(30.0, top))});
      building.grey_roof = rng.bernoulli(0.3);
      building.roof_albedo = flatRoofColour(rng, building.grey_roof);
      building.wall_albedo = facadeColour(rng);
      addRooftopStructures(rng, building, rng.uniformInt(0, 2));
      addBuilding(std::move(building));
    }
    plantTrees(rng, lot, rng.uniformInt(3, 8), 1.8, 3.0);
  }

  // Buildings ------------------------------------------------------------------------------------

  // A building centred at a grid point; local axes turned by quarter_turns·90° from the grid's.
  CityBuilding makeBuilding(const Eigen::Vector2d& grid_centre, int quarter_turns, std::vector<double> xs,
                        std::vector<double> ys, std::vector<std::uint8_t> inside, std::vector<double> heights) {
    CityBuilding building;
    building.origin = city_.streets.toEnu(grid_centre);
    building.angle = city_.streets.angle + quarter_turns * M_PI / 2;
    building.xs = std::move(xs);
    building.ys = std::move(ys);
    building.inside = std::move(inside);
    double ground = std::numeric_limits<double>::infinity();
    for (const auto& ring : building.footprintRings())
      for (const auto& v : ring) ground = std::min(ground, city_.terrain.height(v.x(), v.y()));
    building.ground_z = ground;
    building.base_z = ground - 1.0;
    building.roof_z.resize(heights.size());
    for (std::size_t k = 0; k < heights.size(); ++k) building.roof_z[k] = ground + heights[k];
    return building;
  }

  void setPitchedRoof(CityBuilding& building, RoofShape shape, double pitch) {
    const double span = building.ridge_along_x ? building.ys.back() - building.ys.front()
                                               : building.xs.back() - building.xs.front();
    building.roof_shape = shape;
    building.ridge_z = building.roof_z.front() + span / 2 * std::tan(pitch);
    const double cap = building.ground_z + preset_.max_building_height;
    if (building.ridge_z > cap) building.ridge_z = cap;
  }

  void addRooftopStructures(KeyedRandom& rng, CityBuilding& building, int count) {
    for (int attempt = 0; attempt < 12 * count && static_cast<int>(building.structures.size()) < count; ++attempt) {
      const int i = rng.uniformInt(0, building.nx() - 1), j = rng.uniformInt(0, building.ny() - 1);
      if (!building.cellInside(i, j)) continue;
      const double x0 = building.xs[i], x1 = building.xs[i + 1], y0 = building.ys[j], y1 = building.ys[j + 1];
      const Eigen::Vector2d half(rng.uniform(1.0, 3.0), rng.uniform(1.0, 3.0));
      const double clearance = 2.0;
      if (x1 - x0 < 2 * (half.x() + clearance) || y1 - y0 < 2 * (half.y() + clearance)) continue;
      const Eigen::Vector2d centre(rng.uniform(x0 + half.x() + clearance, x1 - half.x() - clearance),
                                   rng.uniform(y0 + half.y() + clearance, y1 - half.y() - clearance));
      bool overlaps = false;
      for (const auto& other : building.structures)
        overlaps |= ((centre - other.center).cwiseAbs().array() < (half + other.half_size).array() + 1.0).all();
      if (overlaps) continue;
      RooftopStructure structure;
      structure.center = centre;
      structure.half_size = half;
      structure.base_z = building.cellRoofZ(i, j);
      structure.top_z = structure.base_z + rng.uniform(1.0, 3.0);
      building.structures.push_back(structure);
    }
  }

  void addBuilding(CityBuilding building) {
    if (city_.buildings.size() >= kMaxBuildings) return;
    building.id = static_cast<std::uint32_t>(city_.buildings.size() + 1);
    block_buildings_.push_back(building.id);
    city_.buildings.push_back(std::move(building));
  }

  // Trees ----------------------------------------------------------------------------------------

  bool clearOfBuildings(const Eigen::Vector2d& enu, double radius) const {
    for (std::uint32_t id : block_buildings_) {
      const CityBuilding& b = city_.buildings[id - 1];
      const Eigen::Vector2d local = b.toLocal(enu);
      if (b.containsLocal(local) || b.distanceToOutline(local) < radius + 0.5) return false;
    }
    return true;
  }

  void plantTrees(KeyedRandom& rng, const Lot& lot, int count, double min_radius, double max_radius) {
    int planted = 0;
    for (int attempt = 0; attempt < 20 * count && planted < count; ++attempt) {
      const double radius = rng.uniform(min_radius, max_radius);
      if (lot.size().minCoeff() < 2 * radius) continue;
      const Eigen::Vector2d grid(rng.uniform(lot.min.x() + radius * 0.6, lot.max.x() - radius * 0.6),
                                 rng.uniform(lot.min.y() + radius * 0.6, lot.max.y() - radius * 0.6));
      const Eigen::Vector2d enu = city_.streets.toEnu(grid);
      if (!clearOfBuildings(enu, radius)) continue;
      bool crowded = false;
      for (std::uint32_t id : block_trees_) {
        const Tree& other = city_.trees[id - 1];
        crowded |= (other.position - enu).norm() < 0.8 * (radius + other.crown_radii.x());
      }
      if (crowded) continue;
      addTree(rng, enu, radius);
      block_trees_.push_back(static_cast<std::uint32_t>(city_.trees.size()));
      ++planted;
    }
  }

  void addTree(KeyedRandom& rng, const Eigen::Vector2d& enu, double radius) {
    Tree tree;
    tree.id = static_cast<std::uint32_t>(city_.trees.size() + 1);
    tree.position = enu;
    tree.ground_z = city_.terrain.height(enu.x(), enu.y());
    tree.trunk_radius = rng.uniform(0.18, 0.32);
    const double vertical = radius * rng.uniform(0.8, 1.15);
    tree.crown_radii = Eigen::Vector3d(radius * rng.uniform(0.9, 1.1), radius * rng.uniform(0.9, 1.1), vertical);
    tree.crown_center_z = tree.ground_z + vertical + rng.uniform(1.8, 4.0);
    tree.albedo = Eigen::Vector3f(static_cast<float>(rng.uniform(0.07, 0.14)), static_cast<float>(rng.uniform(0.17, 0.28)),
                                  static_cast<float>(rng.uniform(0.05, 0.10)));
    city_.trees.push_back(tree);
  }

  // Rows of trees on the pavements of some street segments.
  void plantStreetTrees() {
    const StreetGrid& s = city_.streets;
    for (int family = 0; family < 2; ++family) {
      const auto& lines = family == 0 ? s.road_u : s.road_v;
      const auto& widths = family == 0 ? s.road_u_width : s.road_v_width;
      const auto& crossing = family == 0 ? s.road_v : s.road_u;
      const auto& crossing_widths = family == 0 ? s.road_v_width : s.road_u_width;
      for (std::size_t k = 0; k < lines.size(); ++k)
        for (std::size_t c = 0; c + 1 < crossing.size(); ++c) {
          KeyedRandom rng(hashKey(seed_, RandomStream::City, {200, static_cast<std::uint64_t>(family), k, c}));
          const double from = crossing[c] + crossing_widths[c] / 2 + s.pavement_width + 4;
          const double to = crossing[c + 1] - crossing_widths[c + 1] / 2 - s.pavement_width - 4;
          for (int side : {-1, 1}) {
            if (!rng.bernoulli(0.4)) continue;
            const double across = lines[k] + side * (widths[k] / 2 + s.pavement_width / 2);
            const double spacing = rng.uniform(10, 16);
            for (double along = from + rng.uniform(0, spacing / 2); along < to; along += spacing) {
              const Eigen::Vector2d grid = family == 0 ? Eigen::Vector2d(across, along) : Eigen::Vector2d(along, across);
              if (grid.cwiseAbs().maxCoeff() > reach_) continue;
              addTree(rng, s.toEnu(grid), rng.uniform(1.8, 2.8));
            }
          }
        }
    }
  }

  // Cars -----------------------------------------------------------------------------------------

  void placeCars() {
    const StreetGrid& s = city_.streets;
    for (int family = 0; family < 2; ++family) {
      const auto& lines = family == 0 ? s.road_u : s.road_v;
      const auto& widths = family == 0 ? s.road_u_width : s.road_v_width;
      const auto& crossing = family == 0 ? s.road_v : s.road_u;
      const auto& crossing_widths = family == 0 ? s.road_v_width : s.road_u_width;
      for (std::size_t k = 0; k < lines.size(); ++k)
        for (std::size_t c = 0; c + 1 < crossing.size(); ++c) {
          KeyedRandom rng(hashKey(seed_, RandomStream::City, {300, static_cast<std::uint64_t>(family), k, c}));
          const double from = crossing[c] + crossing_widths[c] / 2 + 5;
          const double to = crossing[c + 1] - crossing_widths[c + 1] / 2 - 5;
          const double half = widths[k] / 2;
          const Eigen::Vector2d mid_grid = family == 0 ? Eigen::Vector2d(lines[k], (from + to) / 2)
                                                       : Eigen::Vector2d((from + to) / 2, lines[k]);
          const bool core = inSurvey(mid_grid, 60.0);
          // Two driving lanes (opposite directions) and, on some segments, cars parked at the kerb.
          struct Lane { double across; double heading; double min_gap, max_gap; double probability; };
          const double dense = core ? 1.0 : 2.5;
          const std::array<Lane, 4> lanes{{{-half / 2, 0, 6 * dense, 30 * dense, 1.0},
                                           {half / 2, M_PI, 6 * dense, 30 * dense, 1.0},
                                           {-(half - 1.3), 0, 1.0, 8 * dense, 0.35},
                                           {half - 1.3, M_PI, 1.0, 8 * dense, 0.35}}};
          for (const Lane& lane : lanes) {
            if (!rng.bernoulli(lane.probability)) continue;
            double along = from + rng.uniform(0, lane.max_gap);
            for (;;) {
              const double length = rng.uniform(4.1, 4.9);
              if (along + length > to) break;
              const double centre = along + length / 2;
              const Eigen::Vector2d grid = family == 0 ? Eigen::Vector2d(lines[k] + lane.across, centre)
                                                       : Eigen::Vector2d(centre, lines[k] + lane.across);
              if (grid.cwiseAbs().maxCoeff() < reach_) addCar(rng, grid, length, lane.heading + (family == 0 ? M_PI / 2 : 0));
              along += length + rng.uniform(lane.min_gap, lane.max_gap);
            }
          }
        }
    }
  }

  void addCar(KeyedRandom& rng, const Eigen::Vector2d& grid, double length, double grid_heading) {
    Car car;
    car.id = static_cast<std::uint32_t>(city_.cars.size() + 1);
    car.center = city_.streets.toEnu(grid);
    car.heading = city_.streets.angle + grid_heading;
    car.length = length;
    car.width = rng.uniform(1.7, 1.95);
    car.body_height = rng.uniform(0.8, 1.0);
    car.cabin_height = rng.uniform(0.45, 0.65);
    car.cabin_length = length * rng.uniform(0.45, 0.6);
    car.ground_z = city_.terrain.height(car.center.x(), car.center.y());
    car.color = pick(rng, {{0.80f, 0.80f, 0.80f}, {0.05f, 0.05f, 0.06f}, {0.55f, 0.56f, 0.58f},
                           {0.30f, 0.30f, 0.32f}, {0.55f, 0.06f, 0.05f}, {0.06f, 0.14f, 0.42f},
                           {0.12f, 0.25f, 0.15f}, {0.62f, 0.55f, 0.40f}});
    city_.cars.push_back(car);
  }

  const SynthPreset& preset_;
  std::uint64_t seed_;
  City city_;
  double reach_ = 0;
  std::vector<std::uint32_t> block_buildings_, block_trees_;
};

}  // namespace

City generateCity(const SynthPreset& preset, std::uint64_t seed) { return CityBuilder(preset, seed).build(); }

}  // namespace aerial_lift
