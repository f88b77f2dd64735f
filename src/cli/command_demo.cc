// aerial_lift demo [--out DIR] [--preset small]: the whole chain on a synthetic city — synth, train
// the fields, fuse and group the labels, query the dense points, analyse the buildings, every export
// and the evaluation — with a summary table of raw versus lifted figures, stage times and files.
// Stages already done in DIR are not repeated, so an interrupted demo continues where it stopped.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>

#include "aerial_lift/core/json_file.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/eval/scene_evaluation.h"
#include "aerial_lift/field/field_training.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/fusion/instance_grouping.h"
#include "aerial_lift/fusion/semantic_fusion.h"
#include "aerial_lift/lift/run_frame.h"
#include "aerial_lift/lift/run_query.h"
#include "aerial_lift/scene/scene.h"
#include "aerial_lift/synth/preset.h"
#include "aerial_lift/synth/synth_scene.h"
#include "command.h"
#include "run_export.h"
#include "run_inventory.h"
#include "self_path.h"
#include "stage_clock.h"

namespace aerial_lift::cli {
namespace {
namespace fs = std::filesystem;

struct DemoOptions {
  std::string out = "aerial_lift_demo";
  std::string preset = "small";
  std::uint64_t seed = 1;
  std::string dsn;  // optional PostGIS export
  int iterations = 0;  // 0: each training stage's default
  double time_budget = 900;  // seconds per training stage: the radiance field stops there
  int checkpoint_every = TrainOptions().checkpoint_interval;
};

std::string cell(const nlohmann::json& root, const std::vector<std::string>& path, const char* unit = "") {
  const nlohmann::json* node = &root;
  for (const std::string& key : path) {
    if (!node->is_object() || !node->contains(key)) return "-";
    node = &node->at(key);
  }
  if (!node->is_number() || !std::isfinite(node->get<double>())) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.2f%s", node->get<double>(), unit);
  return text;
}

void printSummary(const nlohmann::json& e) {
  std::printf("\nraw 2-D labels versus lifted (synthetic ground truth; test views unless noted)\n");
  std::printf("  %-44s %14s %14s\n", "figure", "raw labels", "lifted");
  const auto row = [](const char* name, const std::string& raw, const std::string& lifted) {
    std::printf("  %-44s %14s %14s\n", name, raw.c_str(), lifted.c_str());
  };
  row("2-D mIoU (fused labels, all views)", cell(e, {"raw_labels", "semantic_all_views", "miou"}),
      cell(e, {"fused_labels", "semantic_all_views", "miou"}));
  row("2-D building IoU (fused labels, all views)", cell(e, {"raw_labels", "semantic_all_views", "building_iou"}),
      cell(e, {"fused_labels", "semantic_all_views", "building_iou"}));
  row("2-D mIoU (semantic field, test views)", cell(e, {"raw_labels", "semantic_test_views", "miou"}),
      cell(e, {"fields", "semantic", "miou"}));
  row("3-D mIoU over the dense points", "-", cell(e, {"points", "semantic", "miou"}));
  row("PQ^scene buildings (grouped masks)", cell(e, {"raw_labels", "sam_pq_test_views", "pq"}),
      cell(e, {"grouped_labels", "groups", "pq"}));
  row("PQ^scene buildings (instance field)", cell(e, {"raw_labels", "sam_pq_test_views", "pq"}),
      cell(e, {"fields", "instance_pq", "pq"}));
  row("PQ^scene buildings over the dense points", "-", cell(e, {"points", "building_pq", "pq"}));
  row("PSNR of the radiance field", "-", cell(e, {"fields", "psnr"}, " dB"));
  row("depth median |error| (% of altitude)", "-", cell(e, {"fields", "depth_median_abs_error_pct_of_altitude"}, " %"));
  row("building footprint IoU (median)", "-", cell(e, {"buildings", "median_footprint_iou"}));
  row("building |height error| (median)", "-", cell(e, {"buildings", "median_abs_height_error_m"}, " m"));
  row("buildings matched (% of the survey area's)", "-", cell(e, {"buildings", "matched_pct"}, " %"));
}

void runDemo(const DemoOptions& o) {
  const fs::path root = o.out, scene_path = root / "scene", run_path = root / "run", exports = root / "export";
  StageClock clock("demo");
  clock.run("synth " + o.preset, fs::exists(scene_path / "geo.json"), [&] {
    SynthOptions synth;
    synth.preset = o.preset;
    synth.seed = o.seed;
    synth.out = scene_path;
    generateSyntheticScene(synth);
  });
  const Scene scene = Scene::open(scene_path);
  Run run = Run::openOrCreate(run_path, scene, o.seed);
  const RunLock lock(run.folder());
  TrainOptions train;
  train.iterations = o.iterations;
  train.time_budget_seconds = o.time_budget;
  train.checkpoint_interval = o.checkpoint_every;
  train.semantic_labels = "fused";
  train.instance_labels = "groups";
  clock.run("train geometry", run.stageDone("geometry"), [&] { trainGeometry(scene, run, train); });
  clock.run("fuse labels", run.stageDone("fusion"), [&] {
    FusionOptions fusion;
    fusion.segmenter = syntheticSegmenter(scene_path.string());
    fuseSemanticLabels(scene, run, fusion);
  });
  clock.run("train semantic (fused labels)", run.stageDone("semantic"), [&] { trainSemantic(scene, run, train); });
  clock.run("group instance masks", run.stageDone("group:groups"), [&] { groupInstanceLabels(scene, run, {}); });
  // The grouped masks are kept where the segmenter itself says building: on the small preset that
  // scored PQ 61.4 against 54.4 for the fused labels' wider building areas, which let masks spill over.
  TrainOptions instance_training = train;
  instance_training.semantic_labels = "raw";
  clock.run("train instance (grouped)", run.stageDone("instance"),
            [&] { trainInstance(scene, run, instance_training); });
  clock.run("query dense points", run.stageDone("query"), [&] { queryRun(scene, run); });
  clock.run("analyse buildings", false, [&] { analyseRun(run, {scene.georeference(), scene.classes()}); });
  clock.run("eval", false, [&] { writeJsonFile(run.evalPath(), evaluateScene(scene, &run)); });

  struct Deliverable {
    const char* format;
    fs::path path;
  };
  const std::vector<Deliverable> deliverables = {
      {"las", exports / "points.las"},         {"ply", exports / "points.ply"},
      {"draco", exports / "points.drc"},       {"meshes", exports / "meshes"},
      {"cityjson", exports / "buildings.city.json"}, {"geojson", exports / "buildings.geojson"},
      {"gpkg", exports / "buildings.gpkg"},    {"csv", exports / "buildings.csv"},
      {"report", exports / "report.html"},    {"gltf", exports / "buildings.glb"},
      {"3dtiles", exports / "tiles3d"},       {"viewer", exports / "viewer"}};
  fs::create_directories(exports);
  std::vector<std::string> written;
  clock.run("export", false, [&] {
    const RunFrame frame{scene.georeference(), scene.classes()};
    for (const Deliverable& d : deliverables) written.push_back(exportRun(run, frame, {d.format, d.path.string(), ""}));
    if (!o.dsn.empty()) written.push_back(exportRun(run, frame, {"postgis", o.dsn, ""}));
  });

  printSummary(readJsonFile(run.evalPath()));
  clock.print();
  std::printf("\nfiles\n  scene  %s\n  run    %s\n", fs::absolute(scene_path).c_str(), fs::absolute(run_path).c_str());
  for (const std::string& line : written) std::printf("  %s\n", line.c_str());
  std::printf("\nsee it: aerial_lift view %s  (then open the address it prints)\n", fs::absolute(run_path).c_str());
}

void setupDemo(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* command = app.add_subcommand("demo", "The whole pipeline on a synthetic city, every export and a summary");
  command->add_option("--out", o->out, "Folder of the scene, run and exports (reused: done stages are skipped)");
  command->add_option("--preset", o->preset, "Synthetic city size")->check(CLI::IsMember(synthPresetNames()));
  command->add_option("--seed", o->seed, "City and training seed");
  command->add_option("--dsn", o->dsn, "Also export to PostGIS (libpq connection string)");
  command->add_option("--iters", o->iterations, "Iterations of every training stage (default: each stage's own)");
  command->add_option("--time-budget", o->time_budget, "Seconds each training stage may take at most (0: no limit)");
  command->add_option("--checkpoint-every", o->checkpoint_every, "Iterations between training checkpoints (a killed demo resumes from the last)")
      ->check(CLI::PositiveNumber);
  command->callback([o] { runDemo(*o); });
}

}  // namespace

AERIAL_LIFT_COMMAND(demo, setupDemo);

}  // namespace aerial_lift::cli
