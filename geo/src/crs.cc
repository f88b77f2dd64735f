// The UTM and other projected definitions come from GDAL/PROJ; the local ENU WKT1 is written by hand
// because no EPSG code exists for it: a LOCAL_CS in metres, in the form GDAL itself prints after
// reading it (PROJ's WKT1 reader keeps two axes, Easting and Northing; the third, up, shares the unit).
#include "aerial_lift/geo/crs.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <ogr_spatialref.h>

#include <GeographicLib/UTMUPS.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>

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

std::string epsgUrl(int code) { return "https://www.opengis.net/def/crs/EPSG/0/" + std::to_string(code); }

std::string singleLineWkt1(const OGRSpatialReference& srs, const std::string& what) {
  char* wkt = nullptr;
  const char* const options[] = {"FORMAT=WKT1_GDAL", "MULTILINE=NO", nullptr};
  if (srs.exportToWkt(&wkt, options) != OGRERR_NONE) {
    CPLFree(wkt);
    throw Error("cannot write the WKT1 of " + what + " with GDAL: " + CPLGetLastErrorMsg());
  }
  std::string text = wkt;
  CPLFree(wkt);
  return text;
}

// The EPSG code of a node of the definition (nullptr: the whole CRS), 0 when it has none.
int epsgOf(const OGRSpatialReference& srs, const char* node) {
  const char* authority = srs.GetAuthorityName(node);
  const char* code = srs.GetAuthorityCode(node);
  if (!authority || !code || std::string(authority) != "EPSG") return 0;
  return std::atoi(code);
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

// The definition as an error message shows it: a WKT is cut after its name.
std::string shown(const std::string& definition) {
  return definition.size() <= 60 ? "\"" + definition + "\"" : "\"" + definition.substr(0, 57) + "...\"";
}

}  // namespace

std::string Crs::code() const {
  if (kind == Kind::LocalEnu) return "ENU";
  if (epsg != 0) return "EPSG:" + std::to_string(epsg);
  return "EPSG:" + std::to_string(horizontal_epsg) + "+" + std::to_string(vertical_epsg);
}

std::string Crs::ogcUrl() const {
  if (kind == Kind::LocalEnu) return "";
  if (epsg != 0) return epsgUrl(epsg);
  return "https://www.opengis.net/def/crs-compound?1=" + epsgUrl(horizontal_epsg) + "&2=" + epsgUrl(vertical_epsg);
}

Crs utmCrs(int zone, bool north) {
  if (zone < 1 || zone > 60)
    throw Error("UTM zone " + std::to_string(zone) + " is out of range (1 to 60)");
  Crs crs;
  crs.kind = Crs::Kind::Utm;
  crs.zone = zone;
  crs.north = north;
  crs.epsg = (north ? 32600 : 32700) + zone;
  crs.horizontal_epsg = crs.epsg;

  QuietGdalErrors quiet;
  OGRSpatialReference srs;
  if (srs.importFromEPSG(crs.epsg) != OGRERR_NONE)
    throw Error("cannot build the definition of " + crs.code() +
                " with GDAL: " + CPLGetLastErrorMsg() +
                " (is the PROJ database proj.db installed? Debian: proj-data)");
  crs.wkt1 = singleLineWkt1(srs, crs.code());
  crs.name = srs.GetName() ? srs.GetName() : "";
  return crs;
}

Crs crsFromDefinition(const std::string& definition) {
  const std::string text = trimmed(definition);
  if (text.empty()) throw Error("empty CRS definition (give EPSG:n)");
  QuietGdalErrors quiet;
  OGRSpatialReference srs;
  if (srs.SetFromUserInput(text.c_str(), OGRSpatialReference::SET_FROM_USER_INPUT_LIMITATIONS_get()) != OGRERR_NONE)
    throw Error("unknown CRS " + shown(text) + ": " + CPLGetLastErrorMsg());
  const std::string described = "CRS " + shown(text) + " (" + (srs.GetName() ? srs.GetName() : "unnamed") + ")";
  if (!srs.IsProjected())
    throw Error(described + " is not a projected CRS: coordinates must be in metres on a map grid");
  if (std::abs(srs.GetLinearUnits() - 1.0) > 1e-12)
    throw Error(described + " is not in metres; only metric CRSs are supported");
  if (srs.IsCompound() && std::abs(srs.GetTargetLinearUnits("VERT_CS") - 1.0) > 1e-12)
    throw Error(described + " has heights that are not in metres; only metric heights are supported");
  int epsg = epsgOf(srs, nullptr);
  int horizontal = srs.IsCompound() ? epsgOf(srs, "PROJCS") : epsg;
  int vertical = srs.IsCompound() ? epsgOf(srs, "VERT_CS") : 0;
  if (epsg == 0 || horizontal == 0 || (srs.IsCompound() && vertical == 0)) {
    // A WKT without authority codes: the EPSG CRS GDAL finds it equal to.
    int matches = 0;
    int* confidences = nullptr;
    OGRSpatialReferenceH* found = srs.FindMatches(nullptr, &matches, &confidences);
    if (matches > 0 && confidences[0] >= 90) {
      const auto* best = OGRSpatialReference::FromHandle(found[0]);
      epsg = epsgOf(*best, nullptr);
      if (horizontal == 0) horizontal = best->IsCompound() ? epsgOf(*best, "PROJCS") : epsg;
      if (vertical == 0 && best->IsCompound()) vertical = epsgOf(*best, "VERT_CS");
    }
    OSRFreeSRSArray(found);
    CPLFree(confidences);
  }
  if (horizontal == 0 || (srs.IsCompound() && vertical == 0))
    throw Error(described + " matches no EPSG code; give it as EPSG:n");
  if (vertical == 0 && epsg / 100 == 326 && epsg % 100 >= 1 && epsg % 100 <= 60) return utmCrs(epsg % 100, true);
  if (vertical == 0 && epsg / 100 == 327 && epsg % 100 >= 1 && epsg % 100 <= 60) return utmCrs(epsg % 100, false);
  Crs crs;
  crs.kind = Crs::Kind::Projected;
  crs.epsg = epsg;
  crs.horizontal_epsg = horizontal;
  crs.vertical_epsg = vertical;
  crs.name = srs.GetName() ? srs.GetName() : "";
  crs.wkt1 = singleLineWkt1(srs, crs.code());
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
