#pragma once
// Converts every point between the scene's local ENU frame and a CRS: ENU → WGS 84 geodetic
// (GeographicLib::LocalCartesian) → UTM of the target zone (GeographicLib::UTMUPS), or any other
// projected CRS through PROJ (GDAL's OGRCoordinateTransformation; see grid_projection.h for
// compound CRSs whose vertical datum PROJ cannot convert).

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "aerial_lift/geo/crs.h"
#include "aerial_lift/geo/georeference.h"

namespace aerial_lift {

class GridProjection;

class CrsTransform {
 public:
  // Throws Error when PROJ has no operation between WGS 84 and a projected target.
  CrsTransform(const Georeference& georeference, const Crs& target);
  ~CrsTransform();
  CrsTransform(const CrsTransform&);
  CrsTransform& operator=(const CrsTransform&) = delete;
  const Crs& target() const { return target_; }

  // UTM: (easting, northing, ellipsoidal height) in the target zone and hemisphere, whatever the
  // zone the point falls in; other projected CRSs: (x, y, height of its vertical datum, or the
  // ellipsoidal height when it has none); ENU target: the point itself. Throws Error when a point
  // is too far outside the target zone for GeographicLib or outside what PROJ can convert.
  Eigen::Vector3d fromEnu(const Eigen::Vector3d& enu) const;
  Eigen::Vector3d toEnu(const Eigen::Vector3d& target_point) const;
  // fromEnu() / toEnu() on every point, in place, in parallel (TBB).
  void fromEnu(std::vector<Eigen::Vector3d>& points_in_out) const;
  void toEnu(std::vector<Eigen::Vector3d>& points_in_out) const;

  // Meridian convergence at the point: bearing of grid north clockwise from true north, degrees
  // (0 for the ENU target).
  double gridConvergenceDeg(const Eigen::Vector3d& enu) const;
  // Point scale factor of the projection on the ellipsoid (excludes the height factor; 1 for ENU).
  double scaleFactor(const Eigen::Vector3d& enu) const;
  GeodeticPoint enuToGeodetic(const Eigen::Vector3d& enu) const {
    return georeference_.enuToGeodetic(enu);
  }
  // A point of the target CRS as WGS 84 geodetic (for the ENU target: enuToGeodetic).
  GeodeticPoint toGeodetic(const Eigen::Vector3d& target_point) const;

 private:
  struct UtmPoint {
    double easting, northing, convergence_deg, scale;
  };
  UtmPoint toUtm(const GeodeticPoint& point) const;
  // Geodetic (lon, lat, h) to the target and back, in place: UTM or the PROJ projection.
  void geodeticToTarget(std::vector<Eigen::Vector3d>& points) const;
  void targetToGeodetic(std::vector<Eigen::Vector3d>& points) const;
  Eigen::Vector3d utmToGeodetic(const Eigen::Vector3d& utm) const;

  Georeference georeference_;
  Crs target_;
  std::unique_ptr<GridProjection> projection_;  // Kind::Projected only
};

}  // namespace aerial_lift
