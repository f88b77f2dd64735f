#include "run_export.h"

#include <algorithm>
#include <filesystem>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/exporters/cityjson_writer.h"
#include "aerial_lift/exporters/csv_writer.h"
#include "aerial_lift/exporters/geojson_writer.h"
#include "aerial_lift/exporters/gltf_writer.h"
#include "aerial_lift/exporters/gpkg_writer.h"
#include "aerial_lift/exporters/mesh_writers.h"
#include "aerial_lift/exporters/pgpointcloud_writer.h"
#include "aerial_lift/exporters/point_export.h"
#include "aerial_lift/exporters/point_writer_registry.h"
#include "aerial_lift/exporters/postgis_writer.h"
#include "aerial_lift/exporters/report_writer.h"
#include "aerial_lift/exporters/tiles3d_writer.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/lift/labelled_points.h"
#include "aerial_lift/lift/run_frame.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "run_inventory.h"
#include "run_viewer.h"

namespace aerial_lift::cli {
namespace fs = std::filesystem;
namespace {

const std::vector<std::string> kBuildingFormats = {"meshes", "cityjson", "geojson", "gpkg", "postgis",
                                                   "csv",    "report",   "gltf",    "3dtiles"};

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

std::string exportPointsOfRun(const Run& run, const RunFrame& frame, const std::string& format,
                              const ExportRequest& request, const Crs& crs) {
  const fs::path labelled = labelledPointsPath(run);
  if (!fs::exists(labelled)) throw fileError(labelled, "not found: run query first");
  PlyReader points(labelled);
  if (format == "pgpointcloud") {
    const std::string table = request.table.empty() ? "aerial_lift_points" : request.table;
    PgPointCloudWriter writer(request.out, table, run.name());
    const PointExportSummary summary =
        exportPoints(points, frame.georeference, crs, writer, writer.target(), frame.classes);
    return std::to_string(summary.points) + " points to pgPointCloud table " + table;
  }
  const std::unique_ptr<PointWriter> writer = makePointWriter(format);
  const PointExportSummary summary = exportPoints(points, frame.georeference, crs, *writer, request.out, frame.classes);
  return std::to_string(summary.points) + " points to " + request.out + " (" + crs.code() + ")";
}

std::string exportBuildingsOfRun(Run& run, const RunFrame& frame, const std::string& format,
                                 const ExportRequest& request, const Crs& crs) {
  const BuildingInventory inventory = runInventory(run, frame);
  nlohmann::json metrics = nlohmann::json::object();
  if (fs::exists(run.evalPath())) metrics = readJsonFile(run.evalPath());
  const BuildingExportContext context{inventory, frame.georeference, crs, run.name(), metrics, ""};
  const fs::path out = request.out;
  if (format == "meshes") {
    const std::size_t files = writeBuildingMeshes(out, context);
    return std::to_string(files) + " mesh files of " + std::to_string(inventory.buildings.size()) +
           " buildings to " + out.string() + " (" + crs.code() + ")";
  }
  if (format == "cityjson") writeCityJson(out, context);
  if (format == "geojson") writeGeoJson(out, context);
  if (format == "gpkg") writeGeoPackage(out, context);
  if (format == "csv") writeCsv(out, context);
  if (format == "report") writeReport(out, context);
  if (format == "gltf") writeGltf(out, context, request.building);
  if (format == "3dtiles") {
    const TilesetSummary tileset = writeTileset(out, context);
    return std::to_string(tileset.buildings) + " buildings in " + std::to_string(tileset.tiles) + " tiles (" +
           std::to_string(tileset.depth) + " levels) to " + out.string();
  }
  if (format == "postgis") {
    const std::string table = request.table.empty() ? "aerial_lift_buildings" : request.table;
    writePostgis(request.out, context, table);
    return std::to_string(inventory.buildings.size()) + " buildings to PostGIS table " + table;
  }
  return std::to_string(inventory.buildings.size()) + " buildings to " + out.string();
}

}  // namespace

std::vector<std::string> exportFormats() {
  std::vector<std::string> formats = pointWriterFormats();
  formats.push_back("pgpointcloud");
  formats.insert(formats.end(), kBuildingFormats.begin(), kBuildingFormats.end());
  formats.push_back("viewer");
  return formats;
}

std::string exportRun(Run& run, const RunFrame& frame, const ExportRequest& request) {
  const std::string format = lowercase(request.format);
  const Crs crs = frame.georeference.resolveCrs(request.crs);
  if (crs.projected() && !frame.georeference.scaleKnown())
    throw Error("the scene was placed without GPS (its scale is unknown): it exports in local ENU model units only, "
                "not in " + crs.code());
  const auto points = pointWriterFormats();
  if (std::find(points.begin(), points.end(), format) != points.end() || format == "pgpointcloud")
    return exportPointsOfRun(run, frame, format, request, crs);
  if (request.building && format != "gltf") throw Error("--building applies to --format gltf only");
  if (std::find(kBuildingFormats.begin(), kBuildingFormats.end(), format) != kBuildingFormats.end())
    return exportBuildingsOfRun(run, frame, format, request, crs);
  if (format == "viewer") {
    const ViewerSummary viewer = writeRunViewer(run, frame, request.out, crs);
    return std::to_string(viewer.points) + " points in " + std::to_string(viewer.tiles) + " tiles and " +
           std::to_string(viewer.buildings) + " buildings to the viewer in " + request.out;
  }
  std::string known;
  for (const std::string& f : exportFormats()) known += (known.empty() ? "" : ", ") + f;
  throw Error("unknown export format '" + request.format + "' (supported: " + known + ")");
}

}  // namespace aerial_lift::cli
