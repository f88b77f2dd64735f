#include "aerial_lift/geo/geoid.h"

#include <ogr_spatialref.h>

#include <cmath>
#include <memory>

#include "aerial_lift/geo/quiet_gdal_errors.h"

namespace aerial_lift {

std::optional<GeodeticPoint> seaLevelToEllipsoidal(const GeodeticPoint& sea_level) {
  QuietGdalErrors quiet;
  OGRSpatialReference egm96, wgs84;
  if (egm96.SetFromUserInput("EPSG:4326+5773") != OGRERR_NONE || wgs84.importFromEPSG(4979) != OGRERR_NONE) return std::nullopt;
  egm96.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRCoordinateTransformationOptions options;
  options.SetBallparkAllowed(false);  // without the grid PROJ would keep the height as it is
  const std::unique_ptr<OGRCoordinateTransformation> transform(OGRCreateCoordinateTransformation(&egm96, &wgs84, options));
  if (!transform) return std::nullopt;
  double x = sea_level.lon, y = sea_level.lat, z = sea_level.height;
  if (!transform->Transform(1, &x, &y, &z) || !std::isfinite(z)) return std::nullopt;
  return GeodeticPoint{y, x, z};
}

}  // namespace aerial_lift
