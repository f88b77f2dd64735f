#pragma once
// OGR geometries of a projected building for the writers that go through GDAL/OGR (GeoPackage) or
// through WKT (PostGIS, CSV).

#include <memory>
#include <ogr_geometry.h>
#include <string>

#include "aerial_lift/exporters/projected_building.h"

namespace aerial_lift {

// The footprint in the output CRS; with_z keeps the ground height of every vertex.
std::unique_ptr<OGRMultiPolygon> footprintGeometry(const ProjectedBuilding& building, bool with_z);
// A closed mesh as a MultiPolygon Z of its triangles (as 3DBAG's lod*_3d layers); triangles that
// collapse at the millimetre are left out.
std::unique_ptr<OGRMultiPolygon> meshMultiPolygon(const BuildingMesh& mesh);
// The same triangles as a PolyhedralSurface Z, the type of a solid's boundary in PostGIS.
std::unique_ptr<OGRPolyhedralSurface> meshPolyhedralSurface(const BuildingMesh& mesh);
// ISO WKT ("MULTIPOLYGON Z (((...)))"), coordinates to 15 significant digits.
std::string isoWkt(const OGRGeometry& geometry);

}  // namespace aerial_lift
