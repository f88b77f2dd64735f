#pragma once
// Private to geo/: WGS 84 geodetic positions to and from a projected CRS other than UTM, through
// PROJ (GDAL's OGRCoordinateTransformation). A compound CRS is converted as a whole when PROJ has
// a real operation for it (a geoid model for its vertical datum); when it has only a "ballpark"
// one — PROJ's fallback when a grid is missing, which for EPSG:7415 without the Dutch grids also
// drops the datum shift and lands 100 m off — the horizontal part is converted on its own and
// heights pass through unchanged, and a note says so once per process. A datum that PROJ knows no
// shift for at all is taken as WGS 84 (PROJ's ballpark operation), with a note too.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/geo/crs.h"
#include "aerial_lift/geo/geodetic_point.h"

namespace aerial_lift {

class GridProjection {
 public:
  // Throws Error when PROJ has no operation between WGS 84 and `crs`.
  explicit GridProjection(const Crs& crs);
  ~GridProjection();
  GridProjection(const GridProjection&);
  GridProjection& operator=(const GridProjection&) = delete;

  // In place: (lon, lat, ellipsoidal height) -> (x, y, height in the CRS's vertical datum; the
  // ellipsoidal height itself for a CRS without one or where it passes through), and back.
  // Thread-safe (each thread uses its own PROJ objects). Throws Error naming a point PROJ cannot convert.
  void forward(std::vector<Eigen::Vector3d>& points) const;
  void inverse(std::vector<Eigen::Vector3d>& points) const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace aerial_lift
