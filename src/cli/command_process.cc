// aerial_lift process SCENE --run RUN --out EXPORT [--segmenter CMD] [--sam CMD] [--time-budget S]:
// the whole chain on any scene, a real survey from `reconstruct` included: geometry; where labels
// exist or label commands are given, the photos' labels, fusion, grouping, the semantic and instance
// fields; the field's dense cloud where the scene has no MVS cloud; query, analyse and every export.
// Resumable (finished stages are kept); what the scene has no data for is skipped and said why, in
// EXPORT/process.json and on stdout.
//
// A survey in blocks (--block-size / --max-photos, or a run planned by `aerial_lift blocks`): the
// field stages and the query run per block (blocks/block_run.h), handed to the processes of an MPI
// launch as they come free (`mpirun -np N aerial_lift process ...`, distributed/block_queue.h) or
// worked through by one process; rank 0 then joins the blocks and exports. `--block K` does only
// block K's work, for schedulers that run one command per block (a Slurm array); the same command
// without --block then joins. Finished blocks are never redone; a failed or killed one is named
// and resumed by the next run.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "aerial_lift/blocks/block_run.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/core/parallel.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/densify/field_dense_cloud.h"
#include "aerial_lift/distributed/block_queue.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/fusion/photo_labels.h"
#include "aerial_lift/lift/run_footprints.h"
#include "aerial_lift/lift/run_frame.h"
#include "aerial_lift/lift/run_query.h"
#include "aerial_lift/scene/scene.h"
#include "command.h"
#include "field_stages.h"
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
  int checkpoint_every = TrainOptions().checkpoint_interval;
  BlockPlanOptions plan;
  bool plan_given = false;  // --block-size or --max-photos
  int block = -1;           // --block K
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

// The photos' own labels, from the user's models where the scene has none; the scene reopened with them.
void labelPhotos(Scene& scene, const ProcessOptions& o, StageClock& clock) {
  if (scene.inventory().semantic_labels == 0 && !o.segmenter.empty()) {
    clock.run("segment photos", false, [&] { labelPhotosWithSegmenter(scene, o.segmenter); });
    scene = Scene::open(o.scene);
  }
  if (samFiles(scene) == 0 && !o.sam.empty()) {
    clock.run("SAM on photos", false, [&] { labelPhotosWithSam(scene, o.sam); });
    scene = Scene::open(o.scene);
  }
}

FieldStageOptions fieldStageOptions(const Scene& scene, const ProcessOptions& o) {
  FieldStageOptions stages;
  stages.train.iterations = o.iterations;
  stages.train.time_budget_seconds = o.time_budget;
  stages.train.checkpoint_interval = o.checkpoint_every;
  stages.segmenter = o.segmenter;
  stages.semantic = scene.inventory().semantic_labels > 0;
  stages.instances = stages.semantic && samFiles(scene) > 0;
  return stages;
}

void reportSkippedStages(const FieldStageOptions& stages, ProcessReport& report) {
  if (stages.semantic && stages.segmenter.empty())
    report.skip("fuse labels", "no --segmenter to label the far views with: the semantic field learns the photos' own labels");
  if (!stages.semantic) report.skip("semantic field", "the scene has no semantic labels and no --segmenter was given");
  if (!stages.instances)
    report.skip("instance field", stages.semantic ? "the scene has no SAM masks and no --sam was given" : "needs the semantic field");
}

// Analyse and every export of a run whose query is done; EXPORT/process.json; the summary on stdout.
void deliver(const ProcessOptions& o, Run& run, bool semantic, StageClock& clock, ProcessReport& report) {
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

void processWholeScene(const ProcessOptions& o) {
  StageClock clock("process");
  ProcessReport report;
  Scene scene = Scene::open(o.scene);
  Run run = Run::openOrCreate(o.run, scene, o.seed);
  const RunLock lock(run.folder());
  labelPhotos(scene, o, clock);
  const FieldStageOptions stages = fieldStageOptions(scene, o);
  reportSkippedStages(stages, report);
  runFieldStages(scene, run, stages, clock);
  if (!scene.hasDensePoints())
    clock.run("densify (field cloud)", run.stageDone("densify"), [&] { densifyRun(scene, run); });
  if (!o.footprints.empty()) recordFootprints(run, FootprintSource{o.footprints, o.footprint_id});
  if (stages.semantic)
    clock.run("query points", run.stageDone("query") && run.findStage("query")->value("labels", "") != "none",
              [&] { queryRun(scene, run); });
  else
    clock.run("colour-only points", run.stageDone("query"), [&] { writeUnlabelledCloud(scene, run); });
  deliver(o, run, stages.semantic, clock, report);
}

// ---- A survey in blocks ----

// The run's plan: the one in RUN/blocks.json, else a new one from the options (written).
BlockPlan runPlan(const Scene& scene, const Run& run, const ProcessOptions& o) {
  if (fs::exists(blockPlanPath(run.folder()))) {
    BlockPlan plan = readBlockPlan(blockPlanPath(run.folder()));
    if (o.plan_given && !(o.plan == plan.options))
      throw fileError(blockPlanPath(run.folder()), "this run is planned with other block options: repeat them, leave "
                                                   "them out, or start a new --run");
    return plan;
  }
  if (!o.plan_given) throw fileError(blockPlanPath(run.folder()), "not found: plan the blocks first (aerial_lift blocks, or --block-size)");
  const BlockPlan plan = planBlocks(scene, run.box(), o.plan);
  writeJsonFile(blockPlanPath(run.folder()), plan.toJson());
  return plan;
}

// One block's stages and query in its own run folder; the block's time recorded with it.
void processBlock(const Scene& scene, const Run& run, const BlockPlan& plan, const Block& block,
                  const FieldStageOptions& stages, int rank) {
  const auto start = std::chrono::steady_clock::now();
  const std::string name = "block " + std::to_string(block.id);
  Progress::message(name, "on rank " + std::to_string(rank) + ": " + std::to_string(block.photos.size()) +
                              " photos, " + blockStatus(run, block.id).text);
  const Scene block_scene = blockScene(scene, block);
  Run block_run = openBlockRun(run, block_scene, plan, block);
  const RunLock lock(block_run.folder());
  block_run.setRecord("failure", nullptr);  // a failure of an earlier run is history once the block runs again
  block_run.save();
  StageClock clock(name);
  runFieldStages(block_scene, block_run, stages, clock);
  queryBlock(block_scene, block_run, block);
  nlohmann::json& record = block_run.stage("block");
  record["rank"] = rank;
  record["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  block_run.save();
}

std::vector<int> unfinishedBlocks(const Run& run, const BlockPlan& plan, int only) {
  std::vector<int> blocks;
  for (const Block& block : plan.blocks) {
    if (only >= 0 && block.id != only) continue;
    const BlockStatus status = blockStatus(run, block.id);
    if (status.done) Progress::message("process", "block " + std::to_string(block.id) + ": already done");
    else blocks.push_back(block.id);
  }
  return blocks;
}

// Per block: photos, where and how long it ran; for process.json and the summary.
nlohmann::json blockTimes(const Run& run, const BlockPlan& plan) {
  nlohmann::json list = nlohmann::json::array();
  for (const Block& block : plan.blocks) {
    const Run block_run = Run::open(blockRunFolder(run, block.id));
    const nlohmann::json* record = block_run.findStage("block");
    list.push_back({{"id", block.id},
                    {"photos", block.photos.size()},
                    {"rank", record->value("rank", 0)},
                    {"wall_seconds", record->value("wall_seconds", 0.0)},
                    {"points", record->value("points", 0)}});
  }
  return list;
}

// What every process of a survey in blocks works with.
struct BlockWork {
  std::optional<Scene> scene;
  std::optional<Run> run;
  std::optional<RunLock> lock;  // the leader's, on the run
  FieldStageOptions stages;
};

// The leader's preparation: the scene (its photos labelled where label commands are given), the
// run and its plan; the blocks still to do go to the queue (or, on bad input, the queue is
// cancelled so that no rank waits, and the error goes on).
void leadBlocks(const ProcessOptions& o, BlockQueue& queue, BlockWork& work, StageClock& clock, ProcessReport& report) {
  try {
    work.scene = Scene::open(o.scene);
    if (!work.scene->hasDensePoints())  // before the run folder is made
      throw fileError(o.scene, "has no dense cloud: a survey in blocks labels the scene's dense points (dense.ply, dense.las or dense.laz)");
    work.run = Run::openOrCreate(o.run, *work.scene, o.seed);
    // The survey's run is the leader's alone; a single block (--block, a scheduler's job) changes
    // only its block's folder, which processBlock holds.
    if (o.block < 0) work.lock.emplace(work.run->folder());
    const BlockPlan plan = runPlan(*work.scene, *work.run, o);
    if (o.block >= static_cast<int>(plan.blocks.size()))
      throw fileError(blockPlanPath(work.run->folder()), "has no block " + std::to_string(o.block) + " (blocks 0-" +
                                                             std::to_string(plan.blocks.size() - 1) + ")");
    labelPhotos(*work.scene, o, clock);
    work.stages = fieldStageOptions(*work.scene, o);
    if (!work.stages.semantic)
      throw fileError(o.scene, "has no semantic labels and no --segmenter was given: blocks are joined by their labelled points");
    reportSkippedStages(work.stages, report);
    queue.start(unfinishedBlocks(*work.run, plan, o.block));
  } catch (...) {
    queue.start({}, true);
    throw;
  }
}

// This process's share of the blocks, as the queue hands them out; a failure is recorded in the
// block's folder and reported to the queue, and the next block follows.
void workOnBlocks(BlockQueue& queue, const BlockWork& work, const BlockPlan& plan) {
  for (int id = queue.next(); id >= 0; id = queue.next()) {
    std::string failure;
    try {
      processBlock(*work.scene, *work.run, plan, plan.blocks[id], work.stages, queue.rank());
    } catch (const std::exception& e) {
      failure = e.what();
      Progress::message("block " + std::to_string(id), "failed: " + failure);
      recordBlockFailure(*work.run, id, failure);
    }
    queue.finished(id, failure);
  }
}

void processBlocks(const ProcessOptions& o, const GlobalOptions& globals) {
  const std::unique_ptr<BlockQueue> queue = makeBlockQueue();
  if (queue->size() > 1 && globals.threads == 0)  // the ranks on one machine share its cores
    setThreadCount(std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / processesOnThisMachine()));
  StageClock clock("process");
  ProcessReport report;
  BlockWork work;
  if (queue->leads()) {
    leadBlocks(o, *queue, work, clock, report);
  } else {
    if (!queue->start({})) return;  // the leader says why
    work.scene = Scene::open(o.scene);
    work.run = Run::open(o.run);
    work.stages = fieldStageOptions(*work.scene, o);
  }
  Run& run = *work.run;
  const BlockPlan plan = readBlockPlan(blockPlanPath(run.folder()));
  const auto blocks_start = std::chrono::steady_clock::now();
  workOnBlocks(*queue, work, plan);
  const std::map<int, std::string> failures = queue->wait();
  if (!queue->leads()) return;
  if (!failures.empty()) {
    std::string text;
    for (const auto& [id, message] : failures) text += (text.empty() ? "block " : "; block ") + std::to_string(id) + ": " + message;
    throw fileError(run.folder(), std::to_string(failures.size()) + " of " + std::to_string(plan.blocks.size()) +
                                      " blocks failed (" + text + "); the same command re-runs only the unfinished ones");
  }
  const double blocks_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - blocks_start).count();
  Progress::message("process", "blocks done in " + formatDuration(blocks_seconds) + " on " + std::to_string(queue->size()) +
                                   (queue->size() == 1 ? " process" : " processes"));
  if (o.block >= 0) return;
  if (!o.footprints.empty()) recordFootprints(run, FootprintSource{o.footprints, o.footprint_id});
  clock.run("join blocks", run.stageDone("query"), [&] { joinBlocks(*work.scene, run, plan); });
  report.json()["blocks"] = {{"plan", {{"columns", plan.columns}, {"rows", plan.rows}, {"margin_m", plan.margin}}},
                             {"processes", queue->size()},
                             {"wall_seconds", blocks_seconds},
                             {"per_block", blockTimes(run, plan)}};
  deliver(o, run, true, clock, report);
}

void setupProcess(CLI::App& app, const GlobalOptions& globals) {
  auto o = std::make_shared<ProcessOptions>();
  CLI::App* command = app.add_subcommand("process", "The whole chain on a scene (e.g. from reconstruct): fields, labels, dense cloud, buildings, every export");
  command->add_option("scene", o->scene, "Scene folder")->required();
  command->add_option("--run", o->run, "Run folder (created if missing; finished stages are kept)")->required();
  command->add_option("--out", o->out, "Folder of the exports and process.json (not with --block)");
  command->add_option("--segmenter", o->segmenter, "Semantic segmenter command with {in} and {out} (photos and far views)");
  command->add_option("--sam", o->sam, "SAM command with {in} and {out}: <stem>.png 16-bit ids or <stem>.json COCO-RLE masks");
  command->add_option("--time-budget", o->time_budget, "Seconds each training stage may take at most (0: no limit)");
  command->add_option("--iters", o->iterations, "Iterations of every training stage (default: each stage's own)");
  command->add_option("--checkpoint-every", o->checkpoint_every, "Iterations between training checkpoints (a killed run resumes from the last)")
      ->check(CLI::PositiveNumber);
  command->add_option("--crs", o->crs, "Output CRS (EPSG:n, utm or enu; default: geo.json's crs, else utm)");
  command->add_option("--footprints", o->footprints, "Official footprints (GPKG, GeoJSON, Shapefile, PG:...): one building each");
  command->add_option("--footprint-id", o->footprint_id, "Field of --footprints carried into every building export");
  command->add_option("--seed", o->seed, "Training seed of a new run");
  CLI::Option* block_size = command->add_option("--block-size", o->plan.block_size,
                                                "A survey in blocks: metres along x and y of a block's core (as aerial_lift blocks)");
  CLI::Option* max_photos = command->add_option("--max-photos", o->plan.max_photos,
                                                "A survey in blocks: cut finer until no block has more training photos");
  CLI::Option* margin = command->add_option("--margin", o->plan.margin,
                                            "Overlap margin of the blocks in metres (default: a tenth of a core's shorter side)");
  command->add_option("--block", o->block, "Only this block's work (a planned run; for schedulers running a command per block)")
      ->check(CLI::NonNegativeNumber);
  command->callback([o, &globals, block_size, max_photos, margin] {
    if (o->footprints.empty() != o->footprint_id.empty()) throw Error("process: --footprints and --footprint-id go together");
    if (o->out.empty() && o->block < 0) throw Error("process: --out is required (except for one block's work, --block)");
    o->plan_given = block_size->count() + max_photos->count() + margin->count() > 0;
    if (o->plan_given) validateBlockPlanOptions(o->plan);
    if (o->plan_given || o->block >= 0 || fs::exists(blockPlanPath(o->run)) || launchedByMpi())
      processBlocks(*o, globals);
    else
      processWholeScene(*o);
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(process, setupProcess);

}  // namespace aerial_lift::cli
