#include "aerial_lift/analytics/continuous_roofs.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>
#include <vector>

#include "aerial_lift/core/union_find.h"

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

int splitRoofsAtSteps(PointChunk& points, const ContinuousRoofOptions& options) {
  // Each id's roof surface: its highest point per cell.
  std::map<std::uint32_t, std::unordered_map<CellKey, double, CellKeyHash>> tops;
  auto cellOf = [&](const Eigen::Vector3d& p) {
    return CellKey{static_cast<std::int64_t>(std::floor(p.x() / options.cell_m)),
                   static_cast<std::int64_t>(std::floor(p.y() / options.cell_m))};
  };
  std::uint32_t next_id = 1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::uint32_t id = points.building_ids[i];
    if (id == 0) continue;
    next_id = std::max(next_id, id + 1);
    auto [it, inserted] = tops[id].try_emplace(cellOf(points.positions[i]), points.positions[i].z());
    if (!inserted) it->second = std::max(it->second, points.positions[i].z());
  }
  // Per id: pieces of cells joined where neighbouring tops differ by at most the step.
  std::map<std::uint32_t, std::unordered_map<CellKey, std::uint32_t, CellKeyHash>> new_id_of_cell;
  const double min_cells = options.min_piece_area_m2 / (options.cell_m * options.cell_m);
  int split = 0;
  for (auto& [id, cells] : tops) {
    std::unordered_map<CellKey, int, CellKeyHash> piece;
    std::vector<std::vector<CellKey>> pieces;
    for (const auto& [start, z] : cells) {
      if (piece.count(start)) continue;
      pieces.emplace_back();
      std::vector<CellKey> stack{start};
      piece[start] = static_cast<int>(pieces.size()) - 1;
      while (!stack.empty()) {
        const CellKey c = stack.back();
        stack.pop_back();
        pieces.back().push_back(c);
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy) {
            const CellKey n{c.x + dx, c.y + dy};
            const auto found = cells.find(n);
            if (found == cells.end() || piece.count(n)) continue;
            if (std::abs(found->second - cells.at(c)) > options.split_step_m) continue;
            piece[n] = static_cast<int>(pieces.size()) - 1;
            stack.push_back(n);
          }
      }
    }
    // The largest piece keeps the id; other large pieces get new ids; small ones keep the id.
    std::vector<std::size_t> order(pieces.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return pieces[a].size() > pieces[b].size(); });
    auto& assigned = new_id_of_cell[id];
    for (std::size_t k = 1; k < order.size(); ++k) {
      if (static_cast<double>(pieces[order[k]].size()) < min_cells) continue;
      for (const CellKey& c : pieces[order[k]]) assigned[c] = next_id;
      ++next_id, ++split;
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::uint32_t id = points.building_ids[i];
    if (id == 0) continue;
    const auto& assigned = new_id_of_cell[id];
    const auto found = assigned.find(cellOf(points.positions[i]));
    if (found != assigned.end()) points.building_ids[i] = found->second;
  }
  return split;
}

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
  const std::uint32_t largest_id = points.building_ids.empty()
                                       ? 0
                                       : *std::max_element(points.building_ids.begin(), points.building_ids.end());
  UnionFind sets(std::size_t{largest_id} + 1);
  int joined = 0;
  for (const auto& [ids, count] : borders) {
    if (count.pairs < options.min_border_pairs ||
        count.continuous < options.min_continuous_share * count.pairs)
      continue;
    const int a = sets.find(static_cast<int>(ids.first)), b = sets.find(static_cast<int>(ids.second));
    if (a == b) continue;
    sets.join(std::max(a, b), std::min(a, b));
    ++joined;
  }
  if (joined > 0)
    for (std::uint32_t& id : points.building_ids)
      if (id != 0) id = static_cast<std::uint32_t>(sets.find(static_cast<int>(id)));
  return joined;
}

}  // namespace aerial_lift
