#pragma once
// Private to the analytics module: a footprint cut into cells by straight lines (a CGAL
// constrained Delaunay triangulation of its rings and the lines; triangles joined into cells
// across unconstrained edges), and its extrusion into a closed building mesh with one roof plane
// per cell — floor, roof, walls along the outline and step walls where neighbouring cells' roofs
// differ — with shared vertices and no T-junctions.

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

// An infinite line through `point` along `direction` (any length but zero).
struct CutLine {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
};

class FootprintSubdivision {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  // `footprint` must be valid with rings that do not touch (extractFootprint's output).
  FootprintSubdivision(const MultiPolygon& footprint, const std::vector<CutLine>& cuts);
  ~FootprintSubdivision();
  FootprintSubdivision(const FootprintSubdivision&) = delete;
  FootprintSubdivision& operator=(const FootprintSubdivision&) = delete;

  std::size_t cellCount() const;
  // The cell holding a point of the footprint, npos outside it.
  std::size_t cellAt(const Eigen::Vector2d& point) const;
  // A point inside the cell (the centroid of its largest triangle).
  Eigen::Vector2d cellSample(std::size_t cell) const;

  // The closed mesh with the floor at floor_z and the roof of cell c on planes[cell_plane[c]]
  // (a x + b y + c z + d = 0, c > 0). nullopt when a roof comes down to the floor, or when two
  // neighbouring cells' roofs cross along their common edge instead of at a vertex (the planes'
  // intersection line was not among the cuts).
  std::optional<BuildingMesh> extrude(double floor_z, const std::vector<Eigen::Vector4d>& planes,
                                      const std::vector<int>& cell_plane) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aerial_lift
