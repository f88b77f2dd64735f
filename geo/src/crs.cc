// The UTM definitions come from GDAL/PROJ; the local ENU WKT1 is written by hand because no EPSG
// code exists for it: a LOCAL_CS in metres, in the form GDAL itself prints after reading it (PROJ's
// WKT1 reader keeps two axes, Easting and Northing; the third, up, shares the unit).
#include "aerial_lift/geo/crs.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <ogr_spatialref.h>

#include <GeographicLib/UTMUPS.hpp>
#include <cmath>
#include <cstdio>

#include "aerial_lift/core/error.h"
#include "aerial_lift/geo/quiet_gdal_errors.h"

namespace aerial_lift {
namespace {

// "22.5431N" / "33.8688S" / "113.9366E": up to 8 decimals, trailing zeros dropped.
std::string formatAngle(double degrees, char positive, char negative) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.8f", std::abs(degrees));
  std::string text = buffer;
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text + (degrees < 0 ? negative : positive);
}

std::string formatNumber(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.15g", value);
  return buffer;
}

}  // namespace

std::string Crs::code() const {
  return kind == Kind::Utm ? "EPSG:" + std::to_string(epsg) : std::string("ENU");
}

std::string Crs::ogcUrl() const {
  return kind == Kind::Utm ? "https://www.opengis.net/def/crs/EPSG/0/" + std::to_string(epsg)
                           : std::string();
}

Crs utmCrs(int zone, bool north) {
  if (zone < 1 || zone > 60)
    throw Error("UTM zone " + std::to_string(zone) + " is out of range (1 to 60)");
  Crs crs;
  crs.kind = Crs::Kind::Utm;
  crs.zone = zone;
  crs.north = north;
  crs.epsg = (north ? 32600 : 32700) + zone;

  QuietGdalErrors quiet;
  OGRSpatialReference srs;
  char* wkt = nullptr;
  const char* const options[] = {"FORMAT=WKT1_GDAL", "MULTILINE=NO", nullptr};
  if (srs.importFromEPSG(crs.epsg) != OGRERR_NONE ||
      srs.exportToWkt(&wkt, options) != OGRERR_NONE) {
    CPLFree(wkt);
    throw Error("cannot build the definition of " + crs.code() +
                " with GDAL: " + CPLGetLastErrorMsg() +
                " (is the PROJ database proj.db installed? Debian: proj-data)");
  }
  crs.wkt1 = wkt;
  CPLFree(wkt);
  crs.name = srs.GetName() ? srs.GetName() : "";
  return crs;
}

Crs localEnuCrs(const GeodeticPoint& origin) {
  const std::string at =
      formatAngle(origin.lat, 'N', 'S') + " " + formatAngle(origin.lon, 'E', 'W');
  Crs crs;
  crs.kind = Crs::Kind::LocalEnu;
  crs.name = "Local ENU at " + at;
  crs.wkt1 = "LOCAL_CS[\"" + crs.name + "\",LOCAL_DATUM[\"East-North-Up tangent plane at " + at +
             ", " + formatNumber(origin.height) + " m above the WGS 84 ellipsoid\",32767]," +
             "UNIT[\"metre\",1,AUTHORITY[\"EPSG\",\"9001\"]],AXIS[\"Easting\",EAST]," +
             "AXIS[\"Northing\",NORTH]]";
  return crs;
}

int standardUtmZone(double lat, double lon) {
  if (!(std::abs(lat) <= 90) || !std::isfinite(lon))
    throw Error("no UTM zone for latitude " + formatNumber(lat) + ", longitude " +
                formatNumber(lon));
  const int zone = GeographicLib::UTMUPS::StandardZone(lat, lon);
  return zone == GeographicLib::UTMUPS::UPS ? 0 : zone;
}

}  // namespace aerial_lift
