#pragma once
// Official building footprints (cadastre, BAG/BGT, OSM) from anything GDAL/OGR reads — GeoPackage,
// GeoJSON, Shapefile, a PostGIS table ("PG:dbname=... tables=...") — converted into the ENU frame
// of a georeference, each with the id that it carries into every building export.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "aerial_lift/geo/georeference.h"
#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

struct OfficialFootprint {
  std::string id;        // the id field's value
  MultiPolygon outline;  // ENU metres, valid, outer rings counter-clockwise
};

struct FootprintRead {
  std::vector<OfficialFootprint> footprints;
  std::size_t features = 0;           // features of the layer inside the window
  std::size_t without_polygon = 0;    // of them: no (multi)polygon geometry, left out
  std::size_t without_id = 0;         // of them: no value in the id field, left out
  std::size_t invalid = 0;            // of them: an outline that is not valid after MakeValid and the
                                      // conversion to ENU, or has no part, left out
  std::string layer;                  // the layer read
  std::string crs;                    // its CRS as found ("EPSG:28992")
};

// The first layer with polygons of `source` (or the layer named after a "|" : "file.gpkg|pand"),
// features whose envelope meets `enu_window` (an OGR spatial filter, so national files stay
// cheap). Outlines in a projected CRS go to ENU through CrsTransform (as the points do), geographic
// ones through WGS 84; `height_m` is the ellipsoidal height they are placed at. An invalid outline
// is repaired (OGR MakeValid) or left out and counted, as is a feature without an id. Errors, one
// line naming the source: cannot open, no polygon layer, no field `id_field` (the fields are
// listed), no CRS, a vertex PROJ cannot convert, an empty window; a PG: source with its password
// in the string (PGPASSWORD or ~/.pgpass keep it out of run.json). An empty `id_field` names each
// outline by its feature id (FID), for polygons that are not buildings (a survey area).
FootprintRead readFootprints(const std::string& source, const std::string& id_field, const Georeference& georeference,
                             double height_m, const Eigen::AlignedBox2d& enu_window);

}  // namespace aerial_lift
