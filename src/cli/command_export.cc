// aerial_lift export RUN --format F --out PATH [--crs EPSG:N|utm|enu]: the labelled points, the
// building meshes or the building inventory in a GIS format (DESIGN.md §5), glTF or 3D Tiles, or the
// web viewer as a static folder.

#include <memory>

#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/lift/run_frame.h"
#include "command.h"
#include "run_export.h"

namespace aerial_lift::cli {
namespace {

void setupExport(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<std::pair<std::string, ExportRequest>>();
  CLI::App* command = app.add_subcommand("export", "Write the labelled points, building meshes or building inventory");
  command->add_option("run", o->first, "Run folder (after query)")->required();
  command->add_option("--format", o->second.format, "las, laz, copc, ply, draco, pgpointcloud, meshes, cityjson, geojson, gpkg, postgis, csv, report, gltf, 3dtiles or viewer")
      ->required();
  command->add_option("--out", o->second.out,
                      "Output file (a folder for meshes, 3dtiles and viewer; a libpq connection string for postgis and pgpointcloud, e.g. "
                      "\"host=localhost dbname=gis\")")
      ->required();
  command->add_option("--crs", o->second.crs,
                      "Output CRS: EPSG:n (any projected CRS in metres), EPSG:h+v, utm (the origin's zone) or enu (local); "
                      "default: geo.json's crs, else utm (runs from point files: the input's)");
  command->add_option("--table", o->second.table,
                      "postgis / pgpointcloud table, created when missing (default aerial_lift_buildings / aerial_lift_points)");
  command->add_option("--building", o->second.building, "gltf: only this building id");
  command->callback([o] {
    Run run = Run::open(o->first);
    const RunLock lock(run.folder());
    Progress::message("export", exportRun(run, openRunFrame(run), o->second));
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(export, setupExport);

}  // namespace aerial_lift::cli
