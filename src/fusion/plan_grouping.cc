#include "aerial_lift/fusion/plan_grouping.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <tuple>
#include <unordered_map>

#include <Eigen/Geometry>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/union_find.h"
#include "aerial_lift/fusion/instance_grouping.h"
#include "aerial_lift/scene/camera.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace {

// The four forward neighbours of a cell (right, up, up-right, up-left): each neighbouring pair once.
constexpr int kDirections = 4;
constexpr int kStep[kDirections][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}};

struct Grid {
  Eigen::Vector2d origin;
  double cell = 1.0;
  int width = 0, height = 0;
  int cellOf(const Eigen::Vector3d& p) const {
    const int x = static_cast<int>(std::floor((p.x() - origin.x()) / cell));
    const int y = static_cast<int>(std::floor((p.y() - origin.y()) / cell));
    return x < 0 || y < 0 || x >= width || y >= height ? -1 : y * width + x;
  }
  std::size_t cells() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
};

// What one view says about a cell it sees in masks: the mask most of its pixels there carry.
struct CellObservation {
  int cell = 0;
  int mask = 0;
};

std::vector<CellObservation> observeCells(const GroupingView& view, const Grid& grid) {
  std::unordered_map<int, std::unordered_map<int, int>> counts;  // cell -> mask -> pixels
  const int pixels = static_cast<int>(view.masks.total());
  for (int p = 0; p < pixels; ++p) {
    const int mask = view.masks(p / view.masks.cols, p % view.masks.cols);
    if (mask == 0 || view.depth.depth(p / view.masks.cols, p % view.masks.cols) <= 0) continue;
    const Eigen::Vector3d point = backProject(view.depth, p);
    const int cell = grid.cellOf(point);
    if (cell < 0) continue;
    ++counts[cell][mask];
  }
  std::vector<CellObservation> observed;
  for (const auto& [cell, masks] : counts) {
    const auto best = std::max_element(masks.begin(), masks.end(), [](const auto& a, const auto& b) {
      return a.second != b.second ? a.second < b.second : a.first > b.first;
    });
    observed.push_back({cell, best->first});
  }
  std::sort(observed.begin(), observed.end(), [](const auto& a, const auto& b) { return a.cell < b.cell; });
  return observed;
}

// The median over views of a pixel's ground size (its depth over the focal length).
double medianPixelGroundSize(const std::vector<GroupingView>& views) {
  std::vector<double> sizes;
  for (const GroupingView& v : views) {
    std::vector<float> depths;
    for (int r = 0; r < v.depth.depth.rows; r += 4)
      for (int c = 0; c < v.depth.depth.cols; c += 4)
        if (v.depth.depth(r, c) > 0 && v.masks(r, c) != 0) depths.push_back(v.depth.depth(r, c));
    if (depths.empty()) continue;
    std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2), depths.end());
    sizes.push_back(depths[depths.size() / 2] / v.depth.view->camera->fx());
  }
  if (sizes.empty()) return 1.0;
  std::nth_element(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2), sizes.end());
  return sizes[sizes.size() / 2];
}

// The shared border of two cores: votes summed over its neighbouring cell pairs.
struct BorderVotes {
  std::uint64_t together = 0, all = 0;
  void add(const BorderVotes& other) { together += other.together, all += other.all; }
  double share() const { return all ? static_cast<double>(together) / static_cast<double>(all) : 0.0; }
};

// Merges the cores of `sets` (union-find over cells) pairwise, the pair whose shared border has the
// highest together share first, while that share exceeds `min_share`; a merged core's borders are
// the sums of its parts'. `for_each_pair(visit)` calls visit(cell, cell, BorderVotes of that pair).
template <typename ForEachPair>
void mergeCoresByBorderVotes(UnionFind& sets, ForEachPair&& for_each_pair, double min_share) {
  std::unordered_map<int, std::unordered_map<int, BorderVotes>> borders;
  for_each_pair([&](int a, int b, const BorderVotes& pair) {
    const int ra = sets.find(a), rb = sets.find(b);
    if (ra != rb) borders[std::min(ra, rb)][std::max(ra, rb)].add(pair);
  });
  auto votesOf = [&](int a, int b) -> BorderVotes& { return borders[std::min(a, b)][std::max(a, b)]; };
  std::unordered_map<int, std::vector<int>> neighbours;
  using Candidate = std::tuple<double, int, int>;  // (share, core, core)
  std::priority_queue<Candidate> queue;
  for (const auto& [a, row] : borders)
    for (const auto& [b, v] : row) {
      neighbours[a].push_back(b), neighbours[b].push_back(a);
      if (v.share() > min_share) queue.emplace(v.share(), a, b);
    }
  while (!queue.empty()) {
    const auto [share, a, b] = queue.top();
    queue.pop();
    if (sets.find(a) != a || sets.find(b) != b) continue;  // one of them was merged since
    if (votesOf(a, b).share() != share) continue;          // a stale entry
    // b into a: a's borders gain b's.
    sets.join(b, a);
    for (int c : neighbours[b]) {
      if (c == a || sets.find(c) != c) continue;
      const BorderVotes moved = votesOf(b, c);
      BorderVotes& kept = votesOf(a, c);
      if (kept.all == 0) neighbours[a].push_back(c), neighbours[c].push_back(a);
      kept.add(moved);
    }
    std::vector<int> current;
    for (int c : neighbours[a])
      if (c != b && c != a && sets.find(c) == c) current.push_back(c);
    std::sort(current.begin(), current.end());
    current.erase(std::unique(current.begin(), current.end()), current.end());
    neighbours[a] = current;
    for (int c : current)
      if (votesOf(a, c).share() > min_share) queue.emplace(votesOf(a, c).share(), a, c);
  }
}

}  // namespace

PlanGroupingResult groupInPlan(const std::vector<GroupingView>& views, const PlanGroupingOptions& options) {
  PlanGroupingResult result;
  result.groups.resize(views.size());
  Grid grid;
  grid.cell = options.cell_m > 0 ? options.cell_m : std::max(0.5, 2.0 * medianPixelGroundSize(views));
  result.cell_m = grid.cell;
  // The plan's extent: every masked building pixel, sampled.
  Eigen::AlignedBox2d extent;
  for (const GroupingView& v : views)
    for (int r = 0; r < v.masks.rows; r += 2)
      for (int c = 0; c < v.masks.cols; c += 2)
        if (v.masks(r, c) != 0 && v.depth.depth(r, c) > 0) extent.extend(backProject(v.depth, r * v.masks.cols + c).head<2>());
  for (std::size_t v = 0; v < views.size(); ++v) result.groups[v] = cv::Mat1i::zeros(views[v].masks.size());
  if (extent.isEmpty()) return result;
  grid.origin = extent.min().array() - grid.cell;
  grid.width = static_cast<int>(std::ceil(extent.sizes().x() / grid.cell)) + 3;
  grid.height = static_cast<int>(std::ceil(extent.sizes().y() / grid.cell)) + 3;
  if (grid.cells() > (std::size_t{1} << 28))
    throw Error("group: the ground plan of " + std::to_string(grid.width) + " x " + std::to_string(grid.height) +
                " cells of " + std::to_string(grid.cell) + " m is too large");

  // Votes of every view for each neighbouring pair: together (same mask) and all.
  struct Votes {
    std::vector<std::uint16_t> together, all;
    std::vector<std::uint16_t> seen;
  };
  tbb::enumerable_thread_specific<Votes> local([&] {
    return Votes{std::vector<std::uint16_t>(grid.cells() * kDirections), std::vector<std::uint16_t>(grid.cells() * kDirections),
                 std::vector<std::uint16_t>(grid.cells())};
  });
  tbb::enumerable_thread_specific<std::vector<int>> mask_of_cell([&] { return std::vector<int>(grid.cells(), 0); });
  tbb::parallel_for(std::size_t{0}, views.size(), [&](std::size_t v) {
    const std::vector<CellObservation> observed = observeCells(views[v], grid);
    std::vector<int>& mask_of = mask_of_cell.local();
    Votes& votes = local.local();
    for (const CellObservation& o : observed) {
      mask_of[static_cast<std::size_t>(o.cell)] = o.mask;
      ++votes.seen[static_cast<std::size_t>(o.cell)];
    }
    for (const CellObservation& o : observed) {
      const int x = o.cell % grid.width, y = o.cell / grid.width;
      for (int d = 0; d < kDirections; ++d) {
        const int nx = x + kStep[d][0], ny = y + kStep[d][1];
        if (nx < 0 || nx >= grid.width || ny >= grid.height) continue;
        const int other = mask_of[static_cast<std::size_t>(ny * grid.width + nx)];
        if (other == 0) continue;
        const std::size_t slot = static_cast<std::size_t>(o.cell) * kDirections + static_cast<std::size_t>(d);
        ++votes.all[slot];
        if (other == o.mask) ++votes.together[slot];
      }
    }
    for (const CellObservation& o : observed) mask_of[static_cast<std::size_t>(o.cell)] = 0;
  });
  std::vector<std::uint32_t> together(grid.cells() * kDirections, 0), all(grid.cells() * kDirections, 0), seen(grid.cells(), 0);
  for (const Votes& votes : local) {
    for (std::size_t k = 0; k < together.size(); ++k) together[k] += votes.together[k], all[k] += votes.all[k];
    for (std::size_t k = 0; k < seen.size(); ++k) seen[k] += votes.seen[k];
  }

  // Cores: cells joined where nearly every vote says together. A single pair of cells is a weak
  // witness (rendered depth smears a roof's border into its neighbour's cells), so cores are then
  // merged by the votes of their whole shared border, most together first (average linkage).
  UnionFind buildings(grid.cells());
  auto forEachPair = [&](auto&& visit) {
    for (std::size_t cell = 0; cell < grid.cells(); ++cell)
      for (int d = 0; d < kDirections; ++d) {
        const std::size_t slot = cell * kDirections + static_cast<std::size_t>(d);
        if (all[slot] == 0) continue;
        const int x = static_cast<int>(cell) % grid.width, y = static_cast<int>(cell) / grid.width;
        visit(static_cast<int>(cell), (y + kStep[d][1]) * grid.width + x + kStep[d][0],
              BorderVotes{together[slot], all[slot]});
      }
  };
  forEachPair([&](int a, int b, const BorderVotes& pair) {
    if (pair.all >= static_cast<std::uint64_t>(options.min_votes) &&
        static_cast<double>(pair.together) > options.core_share * static_cast<double>(pair.all))
      buildings.join(a, b);
  });
  mergeCoresByBorderVotes(buildings, forEachPair, options.min_share);
  std::unordered_map<int, int> cells_of;
  for (std::size_t cell = 0; cell < grid.cells(); ++cell)
    if (seen[cell]) ++cells_of[buildings.find(static_cast<int>(cell))];
  std::vector<std::pair<int, int>> by_size;  // (cells, root)
  for (const auto& [root, cells] : cells_of)
    if (cells * grid.cell * grid.cell >= options.min_area_m2) by_size.emplace_back(cells, root);
  std::sort(by_size.begin(), by_size.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  if (by_size.size() > 65535) by_size.resize(65535);  // group ids are stored in 16 bits
  std::unordered_map<int, int> id_of_root;
  for (std::size_t k = 0; k < by_size.size(); ++k) id_of_root[by_size[k].second] = static_cast<int>(k) + 1;
  result.group_count = static_cast<int>(by_size.size());

  std::vector<int> id_of_cell(grid.cells(), 0);
  for (std::size_t cell = 0; cell < grid.cells(); ++cell)
    if (seen[cell]) {
      const auto id = id_of_root.find(buildings.find(static_cast<int>(cell)));
      if (id != id_of_root.end()) id_of_cell[cell] = id->second;
    }

  // Each view's masked building pixels take the id of the building their cell is in.
  tbb::parallel_for(std::size_t{0}, views.size(), [&](std::size_t v) {
    const GroupingView& view = views[v];
    cv::Mat1i& groups = result.groups[v];
    const int pixels = static_cast<int>(view.masks.total());
    for (int p = 0; p < pixels; ++p) {
      const int r = p / view.masks.cols, c = p % view.masks.cols;
      if (view.masks(r, c) == 0 || view.depth.depth(r, c) <= 0) continue;
      const int cell = grid.cellOf(backProject(view.depth, p));
      if (cell >= 0) groups(r, c) = id_of_cell[static_cast<std::size_t>(cell)];
    }
  });
  return result;
}

}  // namespace aerial_lift
