// aerial_lift analyse RUN | analyse --points FILE... --out RUN: the building inventory (footprints,
// heights, areas, volume, roof planes, LoD1.2/2.2 meshes), RUN/buildings/inventory.json, from the
// labelled points of query or from any classified cloud (LAS/PLY tiles in a projected CRS), per
// official footprint where --footprints gives them.

#include <memory>

#include "aerial_lift/analytics/building_id_cleanup.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/ingest/classified_tiles.h"
#include "aerial_lift/lift/labelled_points.h"
#include "aerial_lift/lift/run_footprints.h"
#include "aerial_lift/lift/run_frame.h"
#include "aerial_lift/lift/run_survey_edge.h"
#include "command.h"
#include "run_inventory.h"

namespace aerial_lift::cli {
namespace {
namespace fs = std::filesystem;

struct AnalyseOptions {
  std::string run, out, crs, class_map, footprints, footprint_id, within = "survey";
  std::vector<std::string> points;
  bool forget_footprints = false;
  BuildingAnalysisOptions analysis;
  SurveyEdgeRequest survey;
  BuildingCleanupOptions pieces = classOnlyCleanupOptions();  // building ids from the class alone
};

nlohmann::json lasCodeCounts(const ClassifiedCloud& cloud) {
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& [code, count] : cloud.las_codes) counts[std::to_string(code)] = count;
  return counts;
}

// analyse --points: the tiles as one labelled cloud in a new (or re-analysed) run.
Run ingestPoints(const AnalyseOptions& o) {
  const ClassTable classes = ClassTable::defaults();
  ClassifiedCloud cloud = readClassifiedTiles({o.points.begin(), o.points.end()}, o.crs,
                                              LasClassMap::fromTable(classes, o.class_map));
  // Footprints are applied here first too, and the survey area read, so that a bad source fails
  // before the run is written.
  if (!o.footprints.empty())
    applyFootprints({o.footprints, o.footprint_id}, cloud.coverage, {*cloud.georeference, classes}, cloud.points);
  if (!o.survey.area.empty()) readSurveyArea(o.survey.area, cloud.coverage, {*cloud.georeference, classes});
  nlohmann::json files = nlohmann::json::array();
  for (const ClassifiedTile& tile : cloud.tiles)
    files.push_back({{"path", fs::absolute(tile.path).lexically_normal().string()}, {"points", tile.points}, {"crs", tile.crs}});
  Run run = Run::openOrCreateForPoints(
      o.out, {{"points", files}, {"crs", cloud.crs.code()}, {"class_map", o.class_map}, {"las_codes", lasCodeCounts(cloud)}});
  const RunLock lock(run.folder());
  writeRunFrame(run, {*cloud.georeference, classes});
  recordCoverage(run, cloud.coverage);
  cloud.points.confidences.assign(cloud.points.size(), 255);  // the classification is given, not inferred
  nlohmann::json record = {{"status", "done"}, {"points", cloud.points.size()}, {"tiles", cloud.tiles.size()}};
  if (o.footprints.empty()) {
    const BuildingCleanupStatistics pieces = buildingIdsFromClass(cloud.points, classes.building(), o.pieces);
    record["buildings_from_class"] = pieces.buildings;
    record["cluster_tolerance_m"] = o.pieces.cluster_tolerance;
    Progress::message("analyse", std::to_string(pieces.buildings) + " separate buildings in the building-class points (" +
                                     std::to_string(pieces.fragments_dropped) + " fragments left out)");
  }
  writeLabelledPoints(labelledPointsPath(run), cloud.points);
  run.stage("ingest") = record;
  run.save();
  return run;
}

// Forgets the run's footprints and gives its points back the building ids they had without them:
// from the class alone for a run from point files; a scene run's come from the field (query).
void forgetFootprints(Run& run, const AnalyseOptions& o) {
  if (recordedFootprints(run)) {
    const fs::path labelled = labelledPointsPath(run);
    if (run.hasScene())
      throw Error("analyse --no-footprints: the building ids of " + labelled.string() +
                  " come from the footprints; `aerial_lift query SCENE --run " + run.folder().string() +
                  " --no-footprints` gives the field's back");
    PointChunk points = readLabelledPoints(labelled);
    buildingIdsFromClass(points, openRunFrame(run).classes.building(), o.pieces);
    writeLabelledPoints(labelled, points);
  }
  recordFootprints(run, std::nullopt);
}

void setupAnalyse(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<AnalyseOptions>();
  CLI::App* command = app.add_subcommand(
      "analyse", "Building inventory (footprints, heights, meshes) from a run's labelled points or from classified point files");
  command->add_option("run", o->run, "Run folder where query has labelled the points");
  command->add_option("--points", o->points, "Classified LAS/PLY tiles to analyse instead of a run (read as one cloud)")
      ->check(CLI::ExistingFile);
  command->add_option("--out", o->out, "Run folder the analysis of --points goes to (created if missing)");
  command->add_option("--crs", o->crs, "CRS of --points when the files record none (or to override): EPSG:n or EPSG:h+v");
  command->add_option("--class-map", o->class_map,
                      "LAS codes to classes beyond the defaults (2 ground, 6 building, 3-5 tree), e.g. \"9=ground,17=building\"");
  command->add_option("--footprints", o->footprints,
                      "Official footprints (GPKG, GeoJSON, Shapefile, \"PG:...\"; \"file|layer\" for a layer): one building each");
  command->add_option("--footprint-id", o->footprint_id, "Field of --footprints whose value every building export carries");
  command->add_flag("--no-footprints", o->forget_footprints, "Forget the footprints recorded with the run");
  command->add_option("--min-points", o->analysis.min_points, "Buildings traced from their points need this many points");
  command->add_option("--min-footprint-points", o->analysis.min_footprint_points,
                      "Footprints with fewer building points inside give no building (reported)");
  command->add_option("--ground-buffer", o->analysis.heights.ground_buffer_m,
                      "Metres around the footprint whose ground points give ground_z");
  command->add_option("--raster-cell", o->analysis.raster.cell_m, "Roof raster cell (m) for volume and roof area");
  command->add_option("--within", o->within,
                      "Buildings listed: survey (inside the survey area, and outside it only complete ones) or all "
                      "(the others flagged partial)")
      ->check(CLI::IsMember({"survey", "all"}));
  command->add_option("--area", o->survey.area,
                      "Survey area polygons (GPKG, GeoJSON, Shapefile, \"PG:...\") instead of the near-nadir photos' ground footprints");
  command->add_option("--cluster-tolerance", o->pieces.cluster_tolerance,
                      "--points without footprints: metres (3-D) between points of one building; roofs stepping more split");
  command->callback([o] {
    if (o->run.empty() == o->points.empty()) throw Error("analyse: give a run folder, or --points FILE... --out RUN");
    if (!o->points.empty() && o->out.empty()) throw Error("analyse --points: --out RUN is required");
    if (o->footprints.empty() != o->footprint_id.empty())
      throw Error("analyse: --footprints and --footprint-id go together");
    if (o->forget_footprints && !o->footprints.empty()) throw Error("analyse: --footprints and --no-footprints exclude each other");
    if (!o->run.empty() && (!o->out.empty() || !o->crs.empty() || !o->class_map.empty()))
      throw Error("analyse RUN: --out, --crs and --class-map are for --points (the run keeps its own)");
    o->survey.within = surveyWithinFromName(o->within);
    Run run = o->points.empty() ? Run::open(o->run) : ingestPoints(*o);
    const RunLock lock(run.folder());
    const RunFrame frame = openRunFrame(run);
    if (!o->survey.area.empty() && o->points.empty()) readSurveyArea(o->survey.area, runCoverage(run), frame);
    if (!o->footprints.empty()) {
      const FootprintSource footprints{o->footprints, o->footprint_id};
      if (o->points.empty()) readRunFootprints(footprints, runCoverage(run), frame);  // a bad source is not recorded
      recordFootprints(run, footprints);
    } else if (o->forget_footprints || !o->points.empty()) {
      forgetFootprints(run, *o);
    }
    analyseRun(run, frame, o->analysis, o->survey);
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(analyse, setupAnalyse);

}  // namespace aerial_lift::cli
