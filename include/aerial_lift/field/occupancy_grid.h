#pragma once
// The occupancy grid of instant-ngp over the field's box: a density value per cell, refreshed every
// few iterations from the field itself (decay 0.95, max with the density at a random point of the
// cell), and a bitfield of the cells whose density exceeds the threshold; rays skip empty cells.
// The grid can start from the MVS surface (cells near MVS points occupied), which is how the
// depth prior concentrates samples from the first iteration on.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace aerial_lift {

struct OccupancyGridConfig {
  int resolution = 128;          // cells along the longest axis of the box (others proportional)
  float decay = 0.95f;
  float threshold = 0.01f;       // occupied when the opacity over one reference step exceeds it
  int update_interval = 16;      // iterations between updates
  int warmup_iterations = 256;   // updates visit every cell until then, a quarter after
};

class OccupancyGrid {
 public:
  // The density callback evaluates the field at normalised positions (3 floats each).
  using DensityFunction = std::function<void(const std::vector<float>& positions, std::vector<float>& density)>;

  OccupancyGrid(const OccupancyGridConfig& config, const Eigen::Vector3d& box_extent, double reference_step);

  const Eigen::Vector3i& resolution() const { return resolution_; }
  std::size_t cellCount() const { return density_.size(); }
  bool occupied(const float* normalized) const {
    const std::size_t c = cellOf(normalized);
    return (bits_[c >> 6] >> (c & 63)) & 1;
  }
  bool occupiedCell(std::size_t cell) const { return (bits_[cell >> 6] >> (cell & 63)) & 1; }
  std::size_t cellOf(const float* normalized) const;
  double occupiedFraction() const;

  void markAllOccupied();
  // Cells within `radius_metres` of any of the points (normalised positions) become occupied,
  // with a density that takes several decays to fade unless the field confirms it.
  void seed(const std::vector<Eigen::Vector3f>& normalized_points, const Eigen::Vector3d& box_extent,
            double radius_metres);
  // One update if `iteration` is due (every update_interval iterations).
  void maybeUpdate(int iteration, const DensityFunction& density, std::mt19937_64& random);

  // Cell densities, for checkpoints (the bitfield is rebuilt from them).
  std::vector<float>& densities() { return density_; }
  const std::vector<float>& densities() const { return density_; }
  void rebuildBits();

 private:
  OccupancyGridConfig config_;
  Eigen::Vector3i resolution_;
  float density_threshold_;  // threshold expressed as a density (per metre)
  std::vector<float> density_;
  std::vector<std::uint64_t> bits_;
};

}  // namespace aerial_lift
