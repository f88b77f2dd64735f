#include "aerial_lift/analytics/footprint_assignment.h"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace aerial_lift {
namespace {

// Cells of the lookup grid: about this many metres, and at most kMaxCells of them.
constexpr double kCellM = 20.0;
constexpr double kMaxCells = 1 << 22;

class FootprintGrid {
 public:
  explicit FootprintGrid(const std::vector<MultiPolygon>& footprints) : footprints_(footprints) {
    for (const MultiPolygon& footprint : footprints) {
      Eigen::AlignedBox2d box;
      for (const Polygon& part : footprint)
        for (const Eigen::Vector2d& p : part.outer.points) box.extend(p);
      boxes_.push_back(box);
      bounds_.extend(box);
    }
    if (bounds_.isEmpty()) return;
    const Eigen::Vector2d size = bounds_.sizes();
    cell_ = std::max(kCellM, std::sqrt(size.x() * size.y() / kMaxCells));
    columns_ = static_cast<long>(size.x() / cell_) + 1;
    rows_ = static_cast<long>(size.y() / cell_) + 1;
    cells_.resize(static_cast<std::size_t>(columns_ * rows_));
    for (std::size_t k = 0; k < boxes_.size(); ++k) {
      if (boxes_[k].isEmpty()) continue;
      const auto [c0, r0] = cellOf(boxes_[k].min());
      const auto [c1, r1] = cellOf(boxes_[k].max());
      for (long r = r0; r <= r1; ++r)
        for (long c = c0; c <= c1; ++c) cells_[static_cast<std::size_t>(r * columns_ + c)].push_back(k);
    }
  }

  // The first footprint holding the point, or -1.
  long find(const Eigen::Vector2d& point) const {
    if (bounds_.isEmpty() || !bounds_.contains(point)) return -1;
    const auto [c, r] = cellOf(point);
    for (std::size_t k : cells_[static_cast<std::size_t>(r * columns_ + c)])
      if (boxes_[k].contains(point) && contains(footprints_[k], point)) return static_cast<long>(k);
    return -1;
  }

 private:
  std::pair<long, long> cellOf(const Eigen::Vector2d& point) const {
    const Eigen::Vector2d local = (point - bounds_.min()) / cell_;
    return {std::clamp(static_cast<long>(local.x()), 0L, columns_ - 1), std::clamp(static_cast<long>(local.y()), 0L, rows_ - 1)};
  }

  const std::vector<MultiPolygon>& footprints_;
  std::vector<Eigen::AlignedBox2d> boxes_;
  Eigen::AlignedBox2d bounds_;
  double cell_ = kCellM;
  long columns_ = 0, rows_ = 0;
  std::vector<std::vector<std::size_t>> cells_;
};

}  // namespace

FootprintAssignment assignFootprintIds(PointChunk& points, int building_class,
                                       const std::vector<MultiPolygon>& footprints) {
  const FootprintGrid grid(footprints);
  points.building_ids.assign(points.size(), 0);
  tbb::parallel_for(std::size_t{0}, points.size(), [&](std::size_t i) {
    if (points.classes[i] != building_class) return;
    const long k = grid.find(points.positions[i].head<2>());
    if (k >= 0) points.building_ids[i] = static_cast<std::uint32_t>(k + 1);
  });
  FootprintAssignment assignment;
  assignment.points_per_footprint.assign(footprints.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points.classes[i] != building_class) continue;
    if (points.building_ids[i] == 0) ++assignment.outside;
    else ++assignment.points_per_footprint[points.building_ids[i] - 1];
  }
  return assignment;
}

}  // namespace aerial_lift
