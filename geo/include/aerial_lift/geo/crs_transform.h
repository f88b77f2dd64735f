#pragma once
// Converts every point between the scene's local ENU frame and an output CRS: ENU → WGS 84
// geodetic (GeographicLib::LocalCartesian) → UTM of the target zone (GeographicLib::UTMUPS).

#include <Eigen/Core>
#include <vector>

#include "aerial_lift/geo/crs.h"
#include "aerial_lift/geo/georeference.h"

namespace aerial_lift {

class CrsTransform {
 public:
  CrsTransform(const Georeference& georeference, const Crs& target);
  const Crs& target() const { return target_; }

  // UTM: (easting, northing, ellipsoidal height) in the target zone and hemisphere, whatever the
  // zone the point falls in; ENU target: the point itself. Throws Error when a point is too far
  // outside the target zone for GeographicLib.
  Eigen::Vector3d fromEnu(const Eigen::Vector3d& enu) const;
  Eigen::Vector3d toEnu(const Eigen::Vector3d& target_point) const;
  // fromEnu() on every point, in place, in parallel (TBB).
  void fromEnu(std::vector<Eigen::Vector3d>& points_in_out) const;

  // Meridian convergence at the point: bearing of grid north clockwise from true north, degrees
  // (0 for the ENU target).
  double gridConvergenceDeg(const Eigen::Vector3d& enu) const;
  // Point scale factor of the projection on the ellipsoid (excludes the height factor; 1 for ENU).
  double scaleFactor(const Eigen::Vector3d& enu) const;
  GeodeticPoint enuToGeodetic(const Eigen::Vector3d& enu) const {
    return georeference_.enuToGeodetic(enu);
  }

 private:
  struct UtmPoint {
    double easting, northing, convergence_deg, scale;
  };
  UtmPoint toUtm(const GeodeticPoint& point) const;

  Georeference georeference_;
  Crs target_;
};

}  // namespace aerial_lift
