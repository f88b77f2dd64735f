#include "aerial_lift/field/occupancy_grid.h"

#include <algorithm>
#include <cmath>

namespace aerial_lift {

OccupancyGrid::OccupancyGrid(const OccupancyGridConfig& config, const Eigen::Vector3d& box_extent,
                             double reference_step)
    : config_(config) {
  const double longest = box_extent.maxCoeff();
  for (int a = 0; a < 3; ++a)
    resolution_[a] = std::max(4, static_cast<int>(std::round(config.resolution * box_extent[a] / longest)));
  // 1 - exp(-sigma * step) > threshold  <=>  sigma > -log(1 - threshold) / step.
  density_threshold_ = static_cast<float>(-std::log(1.0 - config.threshold) / reference_step);
  density_.assign(std::size_t(resolution_.prod()), 0.0f);
  bits_.assign((density_.size() + 63) / 64, 0);
}

std::size_t OccupancyGrid::cellOf(const float* p) const {
  int cell[3];
  for (int a = 0; a < 3; ++a)
    cell[a] = std::clamp(static_cast<int>(p[a] * resolution_[a]), 0, resolution_[a] - 1);
  return std::size_t(cell[0]) + std::size_t(resolution_[0]) * (cell[1] + std::size_t(resolution_[1]) * cell[2]);
}

double OccupancyGrid::occupiedFraction() const {
  std::size_t count = 0;
  for (std::uint64_t word : bits_) count += __builtin_popcountll(word);
  return double(count) / density_.size();
}

void OccupancyGrid::rebuildBits() {
  std::fill(bits_.begin(), bits_.end(), 0);
  for (std::size_t c = 0; c < density_.size(); ++c)
    if (density_[c] > density_threshold_) bits_[c >> 6] |= std::uint64_t{1} << (c & 63);
}

void OccupancyGrid::markAllOccupied() {
  std::fill(density_.begin(), density_.end(), 1e3f * density_threshold_);
  rebuildBits();
}

void OccupancyGrid::seed(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& box_extent,
                         double radius_metres) {
  Eigen::Vector3i reach;
  for (int a = 0; a < 3; ++a)
    reach[a] = static_cast<int>(std::ceil(radius_metres / (box_extent[a] / resolution_[a])));
  const float seeded = 1e3f * density_threshold_;
  for (const auto& p : points) {
    int cell[3];
    for (int a = 0; a < 3; ++a) cell[a] = std::clamp(static_cast<int>(p[a] * resolution_[a]), 0, resolution_[a] - 1);
    for (int z = std::max(0, cell[2] - reach[2]); z <= std::min(resolution_[2] - 1, cell[2] + reach[2]); ++z)
      for (int y = std::max(0, cell[1] - reach[1]); y <= std::min(resolution_[1] - 1, cell[1] + reach[1]); ++y)
        for (int x = std::max(0, cell[0] - reach[0]); x <= std::min(resolution_[0] - 1, cell[0] + reach[0]); ++x)
          density_[std::size_t(x) + std::size_t(resolution_[0]) * (y + std::size_t(resolution_[1]) * z)] = seeded;
  }
  rebuildBits();
}

void OccupancyGrid::maybeUpdate(int iteration, const DensityFunction& density, std::mt19937_64& random) {
  if (iteration % config_.update_interval != 0) return;
  // Which cells to refresh: all of them during warm-up, then a random quarter plus a random
  // quarter of the occupied ones (instant-ngp's schedule).
  std::vector<std::uint32_t> cells;
  if (iteration < config_.warmup_iterations) {
    cells.resize(density_.size());
    for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = static_cast<std::uint32_t>(c);
  } else {
    std::uniform_int_distribution<std::uint32_t> any(0, static_cast<std::uint32_t>(density_.size() - 1));
    for (std::size_t k = 0; k < density_.size() / 4; ++k) cells.push_back(any(random));
    std::vector<std::uint32_t> occupied;
    for (std::size_t c = 0; c < density_.size(); ++c)
      if (occupiedCell(c)) occupied.push_back(static_cast<std::uint32_t>(c));
    std::shuffle(occupied.begin(), occupied.end(), random);
    occupied.resize(occupied.size() / 4);
    cells.insert(cells.end(), occupied.begin(), occupied.end());
  }
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<float> positions(cells.size() * 3), values;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    std::size_t c = cells[k];
    const int x = static_cast<int>(c % resolution_[0]);
    c /= resolution_[0];
    const int y = static_cast<int>(c % resolution_[1]);
    const int z = static_cast<int>(c / resolution_[1]);
    positions[3 * k] = (x + unit(random)) / resolution_[0];
    positions[3 * k + 1] = (y + unit(random)) / resolution_[1];
    positions[3 * k + 2] = (z + unit(random)) / resolution_[2];
  }
  density(positions, values);
  for (float& d : density_) d *= config_.decay;
  for (std::size_t k = 0; k < cells.size(); ++k) density_[cells[k]] = std::max(density_[cells[k]], values[k]);
  rebuildBits();
}

}  // namespace aerial_lift
