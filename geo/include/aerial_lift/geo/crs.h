#pragma once
// An output coordinate reference system: a UTM zone of WGS 84 (EPSG 326zz north / 327zz south) or
// the scene's local ENU frame, with the identifiers that file formats record.

#include <string>

#include "aerial_lift/geo/geodetic_point.h"

namespace aerial_lift {

struct Crs {
  enum class Kind { Utm, LocalEnu };
  Kind kind = Kind::Utm;
  int epsg = 0;       // 326zz / 327zz for UTM, 0 for local ENU
  int zone = 0;       // UTM zone 1..60
  bool north = true;  // UTM hemisphere
  std::string name;   // "WGS 84 / UTM zone 50N", "Local ENU at 22.5431N 113.9366E"
  std::string wkt1;   // OGC WKT1 as GDAL writes it (LOCAL_CS for ENU)

  bool projected() const { return kind == Kind::Utm; }
  // "EPSG:32650" or "ENU".
  std::string code() const;
  // OGC definition URL, e.g. "https://www.opengis.net/def/crs/EPSG/0/32650" (empty for ENU).
  std::string ogcUrl() const;
};

// WGS 84 / UTM zone `zone` (1..60), northern or southern hemisphere; name and single-line WKT1
// come from GDAL (OGRSpatialReference::importFromEPSG, FORMAT=WKT1_GDAL). Throws Error when the
// zone is out of range or GDAL cannot read the definition (PROJ database proj.db missing).
Crs utmCrs(int zone, bool north);

// The local East-North-Up frame (metres) tangent to the WGS 84 ellipsoid at `origin`.
Crs localEnuCrs(const GeodeticPoint& origin);

// The standard UTM zone of a position (GeographicLib::UTMUPS::StandardZone, which applies the
// Norway and Svalbard exceptions); 0 north of 84°N and south of 80°S, where UPS applies.
int standardUtmZone(double lat, double lon);

}  // namespace aerial_lift
