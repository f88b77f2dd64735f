#pragma once
// An output or input coordinate reference system: a UTM zone of WGS 84 (EPSG 326zz north / 327zz
// south), any other projected CRS that PROJ knows (a national grid such as EPSG:28992 RD New, or a
// compound CRS with a vertical datum such as EPSG:7415 = RD New + NAP height), or the scene's
// local ENU frame; with the identifiers that file formats record.

#include <string>

#include "aerial_lift/geo/geodetic_point.h"

namespace aerial_lift {

struct Crs {
  enum class Kind { Utm, Projected, LocalEnu };
  Kind kind = Kind::Utm;
  // The EPSG code of the whole CRS: 326zz / 327zz for UTM, e.g. 28992 or 7415 for a projected or
  // compound CRS; 0 for local ENU and for a compound CRS that has no code of its own.
  int epsg = 0;
  int horizontal_epsg = 0;  // the projected part's code (= epsg unless compound)
  int vertical_epsg = 0;    // the vertical part's code (5709 NAP height), 0 = ellipsoidal heights
  int zone = 0;             // UTM zone 1..60 (Kind::Utm only)
  bool north = true;        // UTM hemisphere
  std::string name;         // "WGS 84 / UTM zone 50N", "Amersfoort / RD New + NAP height", "Local ENU at ..."
  std::string wkt1;         // OGC WKT1 as GDAL writes it (COMPD_CS for compound, LOCAL_CS for ENU)

  bool projected() const { return kind != Kind::LocalEnu; }
  // "EPSG:32650", "EPSG:7415", "EPSG:28992+5709" (compound without a code) or "ENU"; crsFromDefinition()
  // accepts it back.
  std::string code() const;
  // OGC definition URL, e.g. "https://www.opengis.net/def/crs/EPSG/0/7415"; a compound CRS without a
  // code of its own gets OGC's crs-compound URL of its two parts; empty for ENU.
  std::string ogcUrl() const;
};

// WGS 84 / UTM zone `zone` (1..60), northern or southern hemisphere; name and single-line WKT1
// come from GDAL (OGRSpatialReference::importFromEPSG, FORMAT=WKT1_GDAL). Throws Error when the
// zone is out of range or GDAL cannot read the definition (PROJ database proj.db missing).
Crs utmCrs(int zone, bool north);

// The local East-North-Up frame (metres) tangent to the WGS 84 ellipsoid at `origin`.
Crs localEnuCrs(const GeodeticPoint& origin);

// A projected CRS from what a user or a file gives: "EPSG:n" (case-insensitive), "EPSG:h+v" (a
// projected CRS with a vertical one), or a WKT (1 or 2) that GDAL identifies with an EPSG code.
// WGS 84 / UTM codes come back as utmCrs(). Throws Error naming the definition when GDAL does
// not know it, when it is not projected (geographic, geocentric, vertical alone), when its units
// are not metres, or when a WKT matches no EPSG code.
Crs crsFromDefinition(const std::string& definition);

// The standard UTM zone of a position (GeographicLib::UTMUPS::StandardZone, which applies the
// Norway and Svalbard exceptions); 0 north of 84°N and south of 80°S, where UPS applies.
int standardUtmZone(double lat, double lon);

}  // namespace aerial_lift
