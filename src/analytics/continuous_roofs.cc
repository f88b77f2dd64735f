#include "aerial_lift/analytics/continuous_roofs.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace aerial_lift {
namespace {

// A cell of the ground plan and an id's highest point in it.
struct CellKey {
  std::int64_t x = 0, y = 0;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y; }
};
struct CellKeyHash {
  std::size_t operator()(const CellKey& k) const {
    return std::hash<std::int64_t>()(k.x * 73856093LL ^ k.y * 19349663LL);
  }
};

struct BorderCount {
  int pairs = 0, continuous = 0;
};

}  // namespace

int joinContinuousRoofs(PointChunk& points, const ContinuousRoofOptions& options) {
  // Each id's roof surface: its highest point per cell.
  std::unordered_map<CellKey, std::map<std::uint32_t, double>, CellKeyHash> tops;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::uint32_t id = points.building_ids[i];
    if (id == 0) continue;
    const Eigen::Vector3d& p = points.positions[i];
    const CellKey cell{static_cast<std::int64_t>(std::floor(p.x() / options.cell_m)),
                       static_cast<std::int64_t>(std::floor(p.y() / options.cell_m))};
    auto [it, inserted] = tops[cell].try_emplace(id, p.z());
    if (!inserted) it->second = std::max(it->second, p.z());
  }
  // Where two ids meet (one cell, or two neighbouring cells), compare their surfaces.
  std::map<std::pair<std::uint32_t, std::uint32_t>, BorderCount> borders;
  auto compare = [&](const std::map<std::uint32_t, double>& here, const std::map<std::uint32_t, double>& there,
                     bool same_cell) {
    for (const auto& [a, za] : here)
      for (const auto& [b, zb] : there) {
        if (a == b || (same_cell && a > b)) continue;
        BorderCount& count = borders[{std::min(a, b), std::max(a, b)}];
        ++count.pairs;
        count.continuous += std::abs(za - zb) <= options.height_tolerance_m;
      }
  };
  constexpr int kForward[4][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}};  // each neighbouring pair once
  for (const auto& [cell, here] : tops) {
    compare(here, here, true);
    for (const auto& step : kForward) {
      const auto there = tops.find({cell.x + step[0], cell.y + step[1]});
      if (there != tops.end()) compare(here, there->second, false);
    }
  }
  // Union of the ids whose border is mostly continuous; a set keeps its smallest id.
  std::unordered_map<std::uint32_t, std::uint32_t> parent;
  auto find = [&](std::uint32_t x) {
    while (parent.count(x) && parent[x] != x) x = parent[x];
    return x;
  };
  int joined = 0;
  for (const auto& [ids, count] : borders) {
    if (count.pairs < options.min_border_pairs ||
        count.continuous < options.min_continuous_share * count.pairs)
      continue;
    const std::uint32_t a = find(ids.first), b = find(ids.second);
    if (a == b) continue;
    parent[std::max(a, b)] = std::min(a, b);
    parent.try_emplace(std::min(a, b), std::min(a, b));
    ++joined;
  }
  if (joined > 0)
    for (std::uint32_t& id : points.building_ids)
      if (id != 0) id = find(id);
  return joined;
}

}  // namespace aerial_lift
