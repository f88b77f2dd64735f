#include "run_inventory.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>

#include "aerial_lift/analytics/inventory_io.h"
#include "aerial_lift/analytics/roof_pieces.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/lift/labelled_points.h"
#include "aerial_lift/lift/run_footprints.h"
#include "aerial_lift/lift/run_frame.h"

namespace aerial_lift::cli {
namespace fs = std::filesystem;

namespace {

// Building ids that cut one roof into pieces (roof_pieces.h) become one, in the labelled points too
// (written back, so that every export agrees), and those buildings are analysed again. The joins,
// [[piece, the id it joined], ...].
nlohmann::json joinPiecesOfOneRoof(const Run& run, const RunFrame& frame, const Scene& scene,
                                const BuildingAnalysisOptions& options, PointChunk& points, BuildingInventory& inventory) {
  const std::map<std::uint32_t, std::uint32_t> pieces = roofPieces(inventory.buildings);
  nlohmann::json joins = nlohmann::json::array();
  if (pieces.empty()) return joins;
  joinRoofPieces(pieces, points);
  writeLabelledPoints(labelledPointsPath(run), points);
  Progress::message("analyse", std::to_string(pieces.size()) +
                                   " building ids without walls of their own joined the roof they continue");
  inventory = analyseBuildings(points, frame.classes, frame.georeference, options);
  addPhotoCoverage(inventory.buildings, scene.views());
  for (const auto& [piece, into] : pieces) joins.push_back({piece, into});
  return joins;
}

}  // namespace

BuildingInventory analyseRun(Run& run, const RunFrame& frame, const BuildingAnalysisOptions& options,
                             const SurveyEdgeRequest& survey) {
  const auto start = std::chrono::steady_clock::now();
  PointChunk points = readLabelledPoints(labelledPointsPath(run));
  nlohmann::json record = {{"status", "done"}, {"min_points", options.min_points},
                           {"min_footprint_points", options.min_footprint_points}};
  GivenFootprints given;
  if (const auto footprints = recordedFootprints(run)) {
    AppliedFootprints applied = applyFootprints(*footprints, runCoverage(run), frame, points);
    writeLabelledPoints(labelledPointsPath(run), points);
    given = std::move(applied.given);
    record["footprints"] = {{"source", footprints->source},
                            {"id_field", footprints->id_field},
                            {"layer", applied.read.layer},
                            {"crs", applied.read.crs},
                            {"read", applied.read.footprints.size()},
                            {"without_polygon", applied.read.without_polygon},
                            {"without_id", applied.read.without_id},
                            {"invalid", applied.read.invalid},
                            {"over_the_data", given.size()},
                            {"cut_by_the_edge", applied.clipped},
                            {"building_points_in_none", applied.assignment.outside}};
  }
  BuildingInventory inventory = analyseBuildings(points, frame.classes, frame.georeference, options, given);
  const std::optional<Scene> scene = openRunScene(run);
  if (scene) {
    addPhotoCoverage(inventory.buildings, scene->views());
    if (given.empty()) record["roof_pieces_joined"] = joinPiecesOfOneRoof(run, frame, *scene, options, points, inventory);
  }
  const RunSurveyArea area = runSurveyArea(run, frame, scene ? &*scene : nullptr, points, survey);
  applySurveyEdge(inventory, area.area, area.source, survey.within, options.quality);
  fs::create_directories(run.inventoryPath().parent_path());
  writeInventory(run.inventoryPath(), inventory);
  std::size_t with_lod22 = 0;
  for (const Building& b : inventory.buildings) with_lod22 += b.lod22 ? 1 : 0;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Progress::message("analyse", std::to_string(inventory.buildings.size()) + " buildings (" +
                                   std::to_string(with_lod22) + " with LoD2.2 roofs) in " +
                                   std::to_string(seconds) + " s");
  if (!inventory.skipped.empty()) {
    constexpr std::size_t kShown = 5;  // the whole list is in the inventory and the report
    std::string list;
    for (std::size_t k = 0; k < std::min(kShown, inventory.skipped.size()); ++k)
      list += (k ? "; " : "") + inventory.skipped[k].footprint_id + " (" + inventory.skipped[k].reason + ")";
    if (inventory.skipped.size() > kShown) list += "; and " + std::to_string(inventory.skipped.size() - kShown) + " more";
    Progress::message("analyse", std::to_string(inventory.skipped.size()) + " footprints gave no building: " + list);
  }
  std::map<std::string, std::size_t> grades;
  for (const Building& b : inventory.buildings) ++grades[b.quality.grade];
  std::string grade_list;
  for (const auto& [grade, count] : grades) grade_list += (grade_list.empty() ? "" : ", ") + std::to_string(count) + " " + grade;
  if (!inventory.buildings.empty()) Progress::message("analyse", "quality: " + grade_list);
  if (inventory.survey.left_out)
    Progress::message("analyse", std::to_string(inventory.survey.left_out) +
                                     " buildings outside the survey area and not complete left out (--within all keeps them)");
  record["survey"] = surveyEdgeRecord(survey, inventory.survey);
  record["quality"] = grades;
  record["buildings"] = inventory.buildings.size();
  record["lod22"] = with_lod22;
  record["skipped_footprints"] = inventory.skipped.size();
  record["seconds"] = seconds;
  run.stage("analyse") = record;
  run.save();
  return inventory;
}

BuildingInventory runInventory(Run& run, const RunFrame& frame) {
  const fs::path inventory = run.inventoryPath();
  const fs::path points = labelledPointsPath(run);
  const bool fresh = fs::exists(inventory) && run.stageDone("analyse") && isCurrentInventory(inventory) &&
                     (!fs::exists(points) || fs::last_write_time(points) <= fs::last_write_time(inventory));
  return fresh ? readInventory(inventory) : analyseRun(run, frame, {}, recordedSurveyEdge(run));
}

}  // namespace aerial_lift::cli
