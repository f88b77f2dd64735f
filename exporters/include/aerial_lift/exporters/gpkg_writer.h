#pragma once
// Writes the building inventory as an OGC GeoPackage through GDAL/OGR, in the projected output CRS,
// with 3DBAG-like layers.

#include <filesystem>

#include "aerial_lift/exporters/building_export_context.h"

namespace aerial_lift {

// Layers, all with the fields of buildingAttributes() (building_id Integer64, figures Real,
// roof_type String), geometry column "geom", FID "fid", spatial index:
//   buildings  MultiPolygonZ  footprint, z = ground height of each vertex
//   lod12      MultiPolygonZ  the triangles of the LoD 1.2 solid
//   lod22      MultiPolygonZ  the triangles of the LoD 2.2 solid (buildings that have one)
// The SRS is the EPSG definition of context.crs (the LOCAL_CS WKT for local ENU); the run id and
// software are dataset metadata. An empty inventory gives the same layers without features.
void writeGeoPackage(const std::filesystem::path& path, const BuildingExportContext& context);

}  // namespace aerial_lift
