#pragma once
// Writes the building inventory into a PostGIS table (libpq), in one transaction that replaces the
// rows of the same run, so that exporting a run again never duplicates it.

#include <string>

#include "aerial_lift/exporters/building_export_context.h"

namespace aerial_lift {

// `dsn`: a libpq connection string ("host=... port=... dbname=... user=...") or URI; a
// connect_timeout of 10 s applies unless it sets one. `table`: lower-case [schema.]name.
// The table is created when missing:
//   run_id text, <buildingAttributes(): bigint / double precision / text>,
//   footprint geometry(MultiPolygonZ, srid) NOT NULL, lod12 geometry(PolyhedralSurfaceZ, srid)
//   NOT NULL, lod22 geometry(PolyhedralSurfaceZ, srid), software text, exported_at timestamptz,
//   PRIMARY KEY (run_id, building_id), GiST index on footprint,
// with srid = the horizontal EPSG code of context.crs (PostGIS SRIDs are horizontal; heights stay in
// the CRS's vertical datum), 0 for local ENU. In one transaction: the run's rows are deleted
// and every building inserted. Errors are one line naming the server (never the password): no
// connection, PostGIS not installed, a table of another SRID, an empty run id, a failed statement;
// nothing is changed then.
void writePostgis(const std::string& dsn, const BuildingExportContext& context,
                  const std::string& table = "aerial_lift_buildings");

}  // namespace aerial_lift
