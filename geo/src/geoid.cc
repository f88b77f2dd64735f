#include "aerial_lift/geo/geoid.h"

#include <ogr_spatialref.h>

#include <cmath>
#include <memory>

#include "aerial_lift/geo/quiet_gdal_errors.h"

namespace aerial_lift {

std::optional<std::vector<GeodeticPoint>> seaLevelToEllipsoidal(const std::vector<GeodeticPoint>& sea_level) {
  QuietGdalErrors quiet;
  OGRSpatialReference egm96, wgs84;
  if (egm96.SetFromUserInput("EPSG:4326+5773") != OGRERR_NONE || wgs84.importFromEPSG(4979) != OGRERR_NONE) return std::nullopt;
  egm96.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRCoordinateTransformationOptions options;
  options.SetBallparkAllowed(false);  // without the grid PROJ would keep the height as it is
  const std::unique_ptr<OGRCoordinateTransformation> transform(OGRCreateCoordinateTransformation(&egm96, &wgs84, options));
  if (!transform) return std::nullopt;
  std::vector<double> x, y, z;
  for (const GeodeticPoint& p : sea_level) x.push_back(p.lon), y.push_back(p.lat), z.push_back(p.height);
  if (!sea_level.empty() && !transform->Transform(sea_level.size(), x.data(), y.data(), z.data())) return std::nullopt;
  std::vector<GeodeticPoint> ellipsoidal;
  for (std::size_t i = 0; i < sea_level.size(); ++i) {
    if (!std::isfinite(z[i])) return std::nullopt;
    ellipsoidal.push_back({y[i], x[i], z[i]});
  }
  return ellipsoidal;
}

}  // namespace aerial_lift
