// aerial_lift eval SCENE [--run RUN] [--seams BLOCKS.json] [--json]: the paper's metrics against a
// synthetic scene's ground truth, for the raw labels and for what the run has produced so far.

#include <cmath>
#include <iostream>
#include <filesystem>
#include <memory>
#include <optional>

#include "aerial_lift/blocks/block_plan.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/eval/scene_evaluation.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/scene/scene.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {
namespace fs = std::filesystem;

struct EvalOptions {
  std::string scene, run, seams;
  bool json = false;
};

std::string figure(const nlohmann::json& value, const char* unit = "") {
  if (!value.is_number() || !std::isfinite(value.get<double>())) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.2f%s", value.get<double>(), unit);
  return text;
}

void printSemantic(const char* title, const nlohmann::json& s) {
  std::printf("  %-34s mIoU %s  building IoU %s  (", title, figure(s["miou"]).c_str(),
              figure(s["building_iou"]).c_str());
  bool first = true;
  for (const auto& [name, iou] : s["class_iou"].items()) {
    std::printf("%s%s %s", first ? "" : ", ", name.c_str(), figure(iou).c_str());
    first = false;
  }
  std::printf(")\n");
}

void printPanoptic(const char* title, const nlohmann::json& p) {
  std::printf("  %-34s PQ %s  SQ %s  RQ %s  (TP %d, FP %d, FN %d)\n", title, figure(p["pq"]).c_str(),
              figure(p["sq"]).c_str(), figure(p["rq"]).c_str(), p["true_positives"].get<int>(),
              p["false_positives"].get<int>(), p["false_negatives"].get<int>());
}

void printText(const nlohmann::json& r) {
  std::printf("evaluation of %s\n", r["scene"].get<std::string>().c_str());
  if (r.contains("raw_labels") && !r["raw_labels"].is_null()) {
    const auto& raw = r["raw_labels"];
    std::printf("raw 2-D labels\n");
    printSemantic("semantic labels, test views", raw["semantic_test_views"]);
    printSemantic("semantic labels, all views", raw["semantic_all_views"]);
    printPanoptic("SAM masks as buildings, test views", raw["sam_pq_test_views"]);
  }
  if (r.contains("fused_labels") && !r["fused_labels"].is_null()) {
    std::printf("fused 2-D labels (scale-adaptive fusion)\n");
    printSemantic("fused labels, test views", r["fused_labels"]["semantic_test_views"]);
    printSemantic("fused labels, all views", r["fused_labels"]["semantic_all_views"]);
  }
  if (r.contains("fields")) {
    const auto& f = r["fields"];
    std::printf("fields (%d test views)\n", f["test_views"].get<int>());
    std::printf("  %-34s PSNR %s  SSIM %s\n", "radiance field", figure(f["psnr"], " dB").c_str(),
                figure(f["ssim"]).c_str());
    if (f.contains("depth_median_abs_error_m"))
      std::printf("  %-34s median |error| %s (%s of the camera altitude %s)\n", "expected depth",
                  figure(f["depth_median_abs_error_m"], " m").c_str(),
                  figure(f.value("depth_median_abs_error_pct_of_altitude", nlohmann::json()), " %").c_str(),
                  figure(f.value("camera_altitude_m", nlohmann::json()), " m").c_str());
    if (f.contains("semantic")) printSemantic("semantic field", f["semantic"]);
    if (f.contains("instance_pq")) printPanoptic("instance field", f["instance_pq"]);
  }
  if (r.contains("grouped_labels"))
    for (const auto& [name, figures] : r["grouped_labels"].items())
      printPanoptic(("grouped masks (" + name + "), test views").c_str(), figures);
  if (r.contains("points")) {
    std::printf("labelled dense points (query)\n");
    printSemantic("3-D semantic", r["points"]["semantic"]);
    printPanoptic("3-D building instances", r["points"]["building_pq"]);
    if (r["points"].contains("seams")) {
      const auto& seams = r["points"]["seams"];
      std::printf("  %-34s %d of %d split into two ids or more (elsewhere: %d of %d)\n", "true buildings across seams",
                  seams["split_across_seams"].get<int>(), seams["true_buildings_across_seams"].get<int>(),
                  seams["split_elsewhere"].get<int>(), seams["true_buildings_elsewhere"].get<int>());
    }
  }
  if (r.contains("buildings")) {
    const auto& b = r["buildings"];
    std::printf("buildings (analyse) against gt/buildings.geojson, survey area\n");
    std::printf("  %-34s %d of %d (%d in the inventory)\n", "matched by their points", b["matched"].get<int>(),
                b["true_buildings_in_survey_area"].get<int>(), b["inventory_buildings"].get<int>());
    std::printf("  %-34s %d of %d (%d outside left out)\n", "present (half the footprint listed)",
                b["true_buildings_present"].get<int>(), b["true_buildings_in_survey_area"].get<int>(),
                b["inventory_left_out_at_the_survey_edge"].get<int>());
    std::printf("  %-34s median %s  mean %s\n", "footprint IoU", figure(b["median_footprint_iou"]).c_str(),
                figure(b["mean_footprint_iou"]).c_str());
    std::printf("  %-34s median %s  mean %s\n", "|height error|", figure(b["median_abs_height_error_m"], " m").c_str(),
                figure(b["mean_abs_height_error_m"], " m").c_str());
    std::printf("  %-34s area %s  volume %s\n", "median |error|", figure(b["median_abs_area_error_pct"], " %").c_str(),
                figure(b["median_abs_volume_error_pct"], " %").c_str());
  }
}

void setupEval(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* command = app.add_subcommand("eval", "Metrics against a synthetic scene's ground truth");
  command->add_option("scene", o->scene, "Scene folder (with gt/)")->required();
  command->add_option("--run", o->run, "Run folder (without: the raw labels only)");
  command->add_option("--seams", o->seams,
                      "A block plan (blocks.json) whose seams the labelled points are checked along (default: the run's own, if planned in blocks)");
  command->add_flag("--json", o->json, "Print JSON");
  command->callback([o] {
    const Scene scene = Scene::open(o->scene, {false});
    std::unique_ptr<Run> run;
    if (!o->run.empty()) run = std::make_unique<Run>(Run::open(o->run));
    const std::optional<RunLock> lock = run ? std::make_optional<RunLock>(run->folder()) : std::nullopt;
    std::optional<BlockPlan> seams;
    const fs::path plan_path = !o->seams.empty() ? fs::path(o->seams) : run ? blockPlanPath(run->folder()) : fs::path();
    if (!plan_path.empty() && (!o->seams.empty() || fs::exists(plan_path))) seams = readBlockPlan(plan_path);
    const nlohmann::json result = evaluateScene(scene, run.get(), seams ? &*seams : nullptr);
    if (run) writeJsonFile(run->evalPath(), result);  // the report shows these figures
    if (o->json)
      std::cout << result.dump(2) << "\n";
    else
      printText(result);
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(eval, setupEval);

}  // namespace aerial_lift::cli
