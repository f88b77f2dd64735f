// aerial_lift train SCENE --run RUN [--stage ...]: trains the fields, resumably.

#include <filesystem>
#include <memory>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/field/field_training.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/scene/scene.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {
namespace fs = std::filesystem;

struct TrainCommandOptions {
  std::string scene, run, stage = "all", config_file, geometry_from, instance_method = "contrastive";
  std::uint64_t seed = 1;
  TrainOptions train;
};

// Starts RUN's geometry from another run's finished geometry (for experiments that differ only in
// the later stages).
void copyGeometry(const fs::path& from, Run& run) {
  if (run.findStage("geometry")) throw fileError(run.folder(), "already has a geometry stage; --geometry-from needs a new run");
  const Run source = Run::open(from);
  if (!source.stageDone("geometry")) throw fileError(from, "its geometry stage is not done");
  if (source.box().min != run.box().min || source.box().max != run.box().max)
    throw fileError(from, "belongs to another scene box");
  fs::copy_file(source.checkpointPath("geometry"), run.checkpointPath("geometry"), fs::copy_options::overwrite_existing);
  run.stage("geometry") = *source.findStage("geometry");
  run.stage("geometry")["copied_from"] = fs::absolute(from).string();
  run.save();
}

void setupTrain(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<TrainCommandOptions>();
  CLI::App* command = app.add_subcommand("train", "Train the fields (geometry, semantic, instance); resumable");
  command->add_option("scene", o->scene, "Scene folder")->required();
  command->add_option("--run", o->run, "Run folder (created if missing)")->required();
  command->add_option("--stage", o->stage, "Stage to train")->check(CLI::IsMember({"geometry", "semantic", "instance", "all"}));
  command->add_option("--iters", o->train.iterations, "Iterations of each stage trained (default: the stage's)");
  command->add_option("--time-budget", o->train.time_budget_seconds, "Seconds each stage may train at most (0: no limit)");
  command->add_option("--checkpoint-every", o->train.checkpoint_interval, "Iterations between checkpoints")
      ->check(CLI::PositiveNumber);
  command->add_flag("!--no-depth-prior", o->train.depth_prior, "Geometry without the MVS depth prior (no depth loss, no MVS sampling)");
  command->add_option("--semantic-labels", o->train.semantic_labels, "2-D labels of the semantic field")
      ->check(CLI::IsMember({"raw", "fused", "gt"}));
  command->add_option("--instance-labels", o->train.instance_labels,
                      "Masks of the instance field: sam, gt, or a RUN/labels folder written by group (e.g. groups)");
  command->add_option("--instance-method", o->instance_method, "Instance field method")
      ->check(CLI::IsMember({"contrastive", "assignment"}));
  command->footer(
      "A stage once begun keeps its inputs (--no-depth-prior, --semantic-labels, --instance-labels, --instance-method): "
      "left out, they are the run's; other ones are refused with the option named: train them in a new --run "
      "(--geometry-from keeps a finished geometry).");
  command->add_option("--cluster-min-size", o->train.cluster_min_size, "Fewest pixels of a building prototype (HDBSCAN min_cluster_size; assignment: of a slot piece)");
  command->add_option("--cluster-samples", o->train.cluster_samples, "Building pixels, sampled per segment, from which the building prototypes are found");
  command->add_option("--config", o->config_file, "JSON overrides of the field and training configuration");
  command->add_option("--geometry-from", o->geometry_from, "Reuse the finished geometry of another run of the scene");
  command->add_option("--seed", o->seed, "Random seed of a new run");
  command->callback([o, command] {
    const Scene scene = Scene::open(o->scene);
    if (!o->config_file.empty()) o->train.config = readJsonFile(o->config_file);
    o->train.instance_method = instanceMethodFromName(o->instance_method);
    Run run = Run::openOrCreate(o->run, scene, o->seed);
    const RunLock lock(run.folder());
    if (!o->geometry_from.empty()) copyGeometry(o->geometry_from, run);
    const bool all = o->stage == "all";
    const auto given = [command](const std::string& option) { return command->count(option) > 0; };
    if (all || o->stage == "geometry") trainGeometry(scene, run, withRecordedInputs(run, "geometry", o->train, given));
    if (all || o->stage == "semantic") trainSemantic(scene, run, withRecordedInputs(run, "semantic", o->train, given));
    if (all || o->stage == "instance") trainInstance(scene, run, withRecordedInputs(run, "instance", o->train, given));
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(train, setupTrain);

}  // namespace aerial_lift::cli
