#pragma once
// Writes the building footprints as RFC 7946 GeoJSON: WGS 84 longitude/latitude (EPSG:4326)
// whatever the output CRS, with the building attributes as properties.

#include <filesystem>

#include "aerial_lift/exporters/building_export_context.h"

namespace aerial_lift {

// A FeatureCollection with a bbox and one Feature per building (id = building id): a Polygon, or a
// MultiPolygon for several parts, rings closed, exteriors counter-clockwise and holes clockwise
// (right-hand rule), every vertex converted from ENU, 1e-8 degree precision (about 1 mm). The
// properties are buildingAttributes(); heights are those of context.crs's vertical (ellipsoidal
// for UTM, as RFC 7946's altitudes). An empty inventory gives an empty FeatureCollection.
void writeGeoJson(const std::filesystem::path& path, const BuildingExportContext& context);

}  // namespace aerial_lift
