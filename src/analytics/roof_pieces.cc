#include "aerial_lift/analytics/roof_pieces.h"

#include <cmath>

#include "polygon_distance.h"

namespace aerial_lift {
namespace {

bool boundsMeet(const Bounds2d& a, const Bounds2d& b, double gap) {
  return a.min.x() <= b.max.x() + gap && b.min.x() <= a.max.x() + gap && a.min.y() <= b.max.y() + gap &&
         b.min.y() <= a.max.y() + gap;
}

}  // namespace

std::map<std::uint32_t, std::uint32_t> roofPieces(const std::vector<Building>& buildings, const RoofPieceOptions& o) {
  std::vector<Bounds2d> bounds;
  for (const Building& b : buildings) bounds.push_back(boundsOf(b.footprint));
  const auto wall_less = [&](const Building& b) {
    return b.quality.walls_seen_fraction && *b.quality.walls_seen_fraction < o.max_walls_seen;
  };
  // Each piece joins the touching building with walls whose roof height is nearest its own. Two
  // buildings without walls seen never join each other alone: outside the photos' reach every wall
  // goes unseen.
  std::map<std::uint32_t, std::uint32_t> joins;
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    if (!wall_less(buildings[i])) continue;
    double best_step = o.max_step_m;
    for (std::size_t j = 0; j < buildings.size(); ++j) {
      if (j == i || wall_less(buildings[j]) || !boundsMeet(bounds[i], bounds[j], o.max_gap_m)) continue;
      const double step = std::abs(buildings[i].roof_z_70p - buildings[j].roof_z_70p);
      if (step > best_step || boundaryGap(buildings[i].footprint, buildings[j].footprint) > o.max_gap_m) continue;
      best_step = step;
      joins[buildings[i].id] = buildings[j].id;
    }
  }
  return joins;
}

std::size_t joinRoofPieces(const std::map<std::uint32_t, std::uint32_t>& pieces, PointChunk& points) {
  std::size_t changed = 0;
  for (std::uint32_t& id : points.building_ids) {
    const auto found = pieces.find(id);
    if (found == pieces.end()) continue;
    id = found->second;
    ++changed;
  }
  return changed;
}

}  // namespace aerial_lift
