// aerial_lift process SCENE --run RUN --out EXPORT [--segmenter CMD] [--sam CMD] [--time-budget S]:
// the whole chain on any scene, a real survey from `reconstruct` included: geometry; where labels
// exist or label commands are given, the photos' labels, fusion, grouping, the semantic and instance
// fields; the field's dense cloud where the scene has no MVS cloud; query, analyse and every export.
// Resumable (finished stages are kept); what the scene has no data for is skipped and said why, in
// EXPORT/process.json and on stdout.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/densify/field_dense_cloud.h"
#include "aerial_lift/field/field_training.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/fusion/instance_grouping.h"
#include "aerial_lift/fusion/photo_labels.h"
#include "aerial_lift/fusion/semantic_fusion.h"
#include "aerial_lift/lift/run_footprints.h"
#include "aerial_lift/lift/run_frame.h"
#include "aerial_lift/lift/run_query.h"
#include "aerial_lift/scene/scene.h"
#include "command.h"
#include "run_export.h"
#include "run_inventory.h"
#include "stage_clock.h"

namespace aerial_lift::cli {
namespace {
namespace fs = std::filesystem;

struct ProcessOptions {
  std::string scene, run, out, segmenter, sam, crs, footprints, footprint_id;
  std::uint64_t seed = 1;
  int iterations = 0;
  double time_budget = 900;
};

// What the chain did and skipped, for EXPORT/process.json.
class ProcessReport {
 public:
  void skip(const std::string& stage, const std::string& why) {
    json_["skipped"].push_back({{"stage", stage}, {"why", why}});
    Progress::message("process", stage + " skipped: " + why);
  }
  nlohmann::json& json() { return json_; }

 private:
  nlohmann::json json_ = {{"skipped", nlohmann::json::array()}};
};

std::size_t samFiles(const Scene& scene) { return scene.inventory().sam_png + scene.inventory().sam_json; }

void runProcess(const ProcessOptions& o) {
  StageClock clock("process");
  ProcessReport report;
  Scene scene = Scene::open(o.scene);
  Run run = Run::openOrCreate(o.run, scene, o.seed);
  TrainOptions train;
  train.iterations = o.iterations;
  train.time_budget_seconds = o.time_budget;
  clock.run("train geometry", run.stageDone("geometry"), [&] { trainGeometry(scene, run, train); });

  // The photos' own labels, from the user's models where the scene has none.
  if (scene.inventory().semantic_labels == 0 && !o.segmenter.empty()) {
    clock.run("segment photos", false, [&] { labelPhotosWithSegmenter(scene, o.segmenter); });
    scene = Scene::open(o.scene);
  }
  if (samFiles(scene) == 0 && !o.sam.empty()) {
    clock.run("SAM on photos", false, [&] { labelPhotosWithSam(scene, o.sam); });
    scene = Scene::open(o.scene);
  }
  const bool semantic = scene.inventory().semantic_labels > 0;
  const bool instances = semantic && samFiles(scene) > 0;
  if (semantic) {
    train.semantic_labels = "raw";
    if (!o.segmenter.empty()) {
      clock.run("fuse labels", run.stageDone("fusion"), [&] {
        FusionOptions fusion;
        fusion.segmenter = o.segmenter;
        fuseSemanticLabels(scene, run, fusion);
      });
      train.semantic_labels = "fused";
    } else {
      report.skip("fuse labels", "no --segmenter to label the far views with: the semantic field learns the photos' own labels");
    }
    clock.run("train semantic (" + train.semantic_labels + " labels)", run.stageDone("semantic"),
              [&] { trainSemantic(scene, run, train); });
  } else {
    report.skip("semantic field", "the scene has no semantic labels and no --segmenter was given");
  }
  if (instances) {
    GroupingOptions grouping;
    grouping.semantic_labels = train.semantic_labels;
    clock.run("group instance masks", run.stageDone("group:groups"), [&] { groupInstanceLabels(scene, run, grouping); });
    TrainOptions instance_training = train;
    instance_training.instance_labels = "groups";
    instance_training.semantic_labels = "raw";  // the grouped masks are kept where the photos' labels say building
    clock.run("train instance (grouped)", run.stageDone("instance"), [&] { trainInstance(scene, run, instance_training); });
  } else {
    report.skip("instance field", semantic ? "the scene has no SAM masks and no --sam was given" : "needs the semantic field");
  }

  if (!scene.hasDensePoints())
    clock.run("densify (field cloud)", run.stageDone("densify"), [&] { densifyRun(scene, run); });
  if (!o.footprints.empty()) recordFootprints(run, FootprintSource{o.footprints, o.footprint_id});
  if (semantic)
    clock.run("query points", run.stageDone("query") && run.findStage("query")->value("labels", "") != "none",
              [&] { queryRun(scene, run); });
  else
    clock.run("colour-only points", run.stageDone("query"), [&] { writeUnlabelledCloud(scene, run); });

  const RunFrame frame = openRunFrame(run);
  const fs::path exports = o.out;
  fs::create_directories(exports);
  std::vector<std::pair<std::string, fs::path>> deliverables = {
      {"las", exports / "points.las"}, {"ply", exports / "points.ply"}, {"draco", exports / "points.drc"}};
  if (semantic) {
    clock.run("analyse buildings", false, [&] { analyseRun(run, frame); });
    for (const auto& [format, path] : std::vector<std::pair<std::string, fs::path>>{
             {"meshes", exports / "meshes"}, {"cityjson", exports / "buildings.city.json"},
             {"geojson", exports / "buildings.geojson"}, {"gpkg", exports / "buildings.gpkg"},
             {"csv", exports / "buildings.csv"}, {"report", exports / "report.html"}})
      deliverables.emplace_back(format, path);
  } else {
    report.skip("buildings (analyse, meshes, GIS feeds, report)", "no semantic labels: no point is known to be a building");
  }
  std::vector<std::string> written;
  clock.run("export", false, [&] {
    for (const auto& [format, path] : deliverables) written.push_back(exportRun(run, frame, {format, path.string(), o.crs}));
  });

  nlohmann::json& json = report.json();
  json["scene"] = fs::absolute(o.scene).lexically_normal().string();
  json["run"] = fs::absolute(o.run).lexically_normal().string();
  json["stages"] = run.stages();
  json["files"] = written;
  writeJsonFile(exports / "process.json", json);
  clock.print();
  if (const nlohmann::json* geometry = run.findStage("geometry"); geometry && geometry->contains("held_out")) {
    const nlohmann::json& held_out = geometry->at("held_out");
    const auto figure = [&](const char* key) {  // null (no figure) once read back from run.json
      const auto found = held_out.find(key);
      return found != held_out.end() && found->is_number() ? found->get<double>() : std::nan("");
    };
    char nearest[96] = "";
    if (std::isfinite(figure("psnr_nearest_code")))
      std::snprintf(nearest, sizeof nearest, "%.2f dB with the nearest training photo's appearance code, ", figure("psnr_nearest_code"));
    std::printf("\nheld-out photos (%d): PSNR %s%.2f dB with the mean code; rendered depth vs SfM points: median %.3f m\n",
                held_out.value("views", 0), nearest, figure("psnr_mean_code"), figure("sfm_depth_error_median_m"));
  }
  std::printf("\nfiles\n");
  for (const std::string& line : written) std::printf("  %s\n", line.c_str());
  for (const auto& skipped : json["skipped"])
    std::printf("skipped: %s (%s)\n", skipped["stage"].get<std::string>().c_str(), skipped["why"].get<std::string>().c_str());
}

void setupProcess(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<ProcessOptions>();
  CLI::App* command = app.add_subcommand("process", "The whole chain on a scene (e.g. from reconstruct): fields, labels, dense cloud, buildings, every export");
  command->add_option("scene", o->scene, "Scene folder")->required();
  command->add_option("--run", o->run, "Run folder (created if missing; finished stages are kept)")->required();
  command->add_option("--out", o->out, "Folder of the exports and process.json")->required();
  command->add_option("--segmenter", o->segmenter, "Semantic segmenter command with {in} and {out} (photos and far views)");
  command->add_option("--sam", o->sam, "SAM command with {in} and {out}: <stem>.png 16-bit ids or <stem>.json COCO-RLE masks");
  command->add_option("--time-budget", o->time_budget, "Seconds each training stage may take at most (0: no limit)");
  command->add_option("--iters", o->iterations, "Iterations of every training stage (default: each stage's own)");
  command->add_option("--crs", o->crs, "Output CRS (EPSG:n, utm or enu; default: geo.json's crs, else utm)");
  command->add_option("--footprints", o->footprints, "Official footprints (GPKG, GeoJSON, Shapefile, PG:...): one building each");
  command->add_option("--footprint-id", o->footprint_id, "Field of --footprints carried into every building export");
  command->add_option("--seed", o->seed, "Training seed of a new run");
  command->callback([o] {
    if (o->footprints.empty() != o->footprint_id.empty()) throw Error("process: --footprints and --footprint-id go together");
    runProcess(*o);
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(process, setupProcess);

}  // namespace aerial_lift::cli
