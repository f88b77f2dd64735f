#include "aerial_lift/field/field_training.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <random>

#include "aerial_lift/cluster/hdbscan.h"
#include "aerial_lift/cluster/centroids.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/checkpoint.h"
#include "aerial_lift/field/weighted_samples.h"
#include "aerial_lift/field/geometry_trainer.h"
#include "aerial_lift/field/label_sources.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/semantic_trainer.h"
#include "aerial_lift/field/trained_fields.h"
#include "aerial_lift/field/training_pixels.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace {

using Clock = std::chrono::steady_clock;

// Applies a stage's JSON overrides on top of its defaults.
nlohmann::json merged(nlohmann::json defaults, const nlohmann::json& overrides) {
  defaults.merge_patch(overrides);
  return defaults;
}

nlohmann::json stageOverrides(const TrainOptions& options, const char* stage) {
  return options.config.contains(stage) ? options.config.at(stage) : nlohmann::json::object();
}

// The loop every stage runs: steps until the iteration count or the time budget, with progress,
// periodic atomic checkpoints, and the stage record kept current in run.json. `finish` completes
// the final checkpoint (e.g. with cluster centroids) before the stage is marked done.
template <typename Trainer, typename Describe>
void runStage(const char* name, Run& run, Trainer& trainer, int iterations, const TrainOptions& options,
              Describe describe, const std::function<void(Checkpoint&)>& finish = {}) {
  nlohmann::json& record = run.stage(name);
  double seconds = record.value("seconds", 0.0);
  auto checkpoint = [&](bool final) {
    Checkpoint state;
    trainer.save(state);
    if (final && finish) finish(state);
    state.write(run.checkpointPath(name));
    record["iteration"] = trainer.iteration();
    record["seconds"] = seconds;
    if (final) record["status"] = "done";
    run.save();
  };
  Progress progress(std::string("train ") + name, iterations, "it");
  progress.advance(trainer.iteration());
  auto last = Clock::now();
  while (trainer.iteration() < iterations) {
    if (options.time_budget_seconds > 0 && seconds >= options.time_budget_seconds) {
      Progress::message(std::string("train ") + name, "time budget spent at iteration " +
                                                          std::to_string(trainer.iteration()));
      break;
    }
    const auto statistics = trainer.step();
    const auto now = Clock::now();
    seconds += std::chrono::duration<double>(now - last).count();
    last = now;
    progress.setNote(describe(statistics));
    progress.advance();
    record["last"] = describe(statistics);
    if (trainer.iteration() % options.checkpoint_interval == 0) checkpoint(false);
  }
  progress.finish();
  checkpoint(true);
}

GeometryTrainingConfig geometryTrainingConfig(const nlohmann::json& record) {
  return GeometryTrainingConfig::fromJson(record.at("training"));
}

void requireGeometry(const Run& run, const char* stage) {
  if (!run.stageDone("geometry"))
    throw fileError(run.folder(), std::string("the ") + stage + " stage needs the geometry stage first "
                                                                  "(aerial_lift train --stage geometry)");
}

// Restores an interrupted stage from its last checkpoint, if it has one.
template <typename Trainer>
void resume(const Run& run, const char* stage, Trainer& trainer) {
  const std::filesystem::path path = run.checkpointPath(stage);
  if (!std::filesystem::exists(path)) return;
  trainer.restore(Checkpoint::read(path));
  Progress::message(std::string("train ") + stage,
                    "resuming from iteration " + std::to_string(trainer.iteration()) + " (" + path.string() + ")");
}

bool skipDone(const Run& run, const char* stage) {
  if (!run.stageDone(stage)) return false;
  Progress::message(std::string("train ") + stage, "already done (" + run.checkpointPath(stage).string() + ")");
  return true;
}

}  // namespace

void trainGeometry(const Scene& scene, Run& run, const TrainOptions& options) {
  if (skipDone(run, "geometry")) return;
  nlohmann::json& record = run.stage("geometry");
  if (!record.contains("field")) {
    GeometryTrainingConfig defaults;
    defaults.depth_prior = options.depth_prior;
    if (options.iterations > 0) defaults.iterations = options.iterations;
    const nlohmann::json overrides = stageOverrides(options, "geometry");
    record["field"] = merged(RadianceFieldConfig().toJson(), overrides.value("field", nlohmann::json::object()));
    record["training"] = merged(defaults.toJson(), overrides.value("training", nlohmann::json::object()));
    record["status"] = "running";
    run.save();
  }
  const GeometryTrainingConfig config = geometryTrainingConfig(record);
  auto field = makeRadianceField(record, run.box(), run.seed());
  auto occupancy = makeOccupancyGrid(record, run.box());
  TrainingPixelsOptions pixel_options;
  pixel_options.depth = config.depth_prior;
  const TrainingPixels pixels(scene, scene.trainViews(), pixel_options);
  GeometryTrainer trainer(pixels, run.box(), *field, *occupancy, config, run.seed());
  resume(run, "geometry", trainer);
  runStage("geometry", run, trainer, config.iterations, options, [](const StepStatistics& s) {
    char note[128];
    std::snprintf(note, sizeof note, "psnr %.2f dB  loss %.5f  %zu rays  %.1f samples/ray",
                  -10.0 * std::log10(std::max(1e-10f, s.colour_mse)), s.loss, s.rays,
                  double(s.samples) / std::max<std::size_t>(1, s.rays));
    return std::string(note);
  });
}

void trainSemantic(const Scene& scene, Run& run, const TrainOptions& options) {
  if (skipDone(run, "semantic")) return;
  requireGeometry(run, "semantic");
  nlohmann::json& record = run.stage("semantic");
  if (!record.contains("field")) {
    LabelFieldConfig field;
    field.outputs = scene.classes().count();
    LabelTrainingConfig defaults;
    if (options.iterations > 0) defaults.iterations = options.iterations;
    const nlohmann::json overrides = stageOverrides(options, "semantic");
    record["field"] = merged(field.toJson(), overrides.value("field", nlohmann::json::object()));
    record["training"] = merged(defaults.toJson(), overrides.value("training", nlohmann::json::object()));
    record["labels"] = options.semantic_labels;
    record["building_class"] = scene.classes().building();
    record["status"] = "running";
    run.save();
  }
  const LabelTrainingConfig config = LabelTrainingConfig::fromJson(record.at("training"), {});
  const TrainedFields geometry = TrainedFields::load(run);
  auto head = makeLabelField(record, *geometry.radiance, run.box(), run.seed() + 10);
  TrainingPixelsOptions pixel_options;
  pixel_options.depth = false;
  pixel_options.semantic = semanticSource(scene, run, record.at("labels").get<std::string>());
  const TrainingPixels pixels(scene, scene.trainViews(), pixel_options);
  SemanticTrainer trainer(pixels, run.box(), *geometry.radiance, *geometry.occupancy, geometry.marching, *head, config,
                          run.seed() + 11);
  resume(run, "semantic", trainer);
  runStage("semantic", run, trainer, config.iterations, options, [](const LabelStepStatistics& s) {
    char note[96];
    std::snprintf(note, sizeof note, "cross-entropy %.4f  batch accuracy %.1f%%", s.loss, 100.0 * s.accuracy);
    return std::string(note);
  });
}

namespace {

// Contrastive Lift's instance ids: HDBSCAN over the rendered embeddings of supervised (building)
// pixels of the training views; the clusters' centroids are what rendering and querying assign to.
nlohmann::json clusterEmbeddings(const RadianceField& radiance, const OccupancyGrid& occupancy, const SceneBox& box,
                                 const MarchingConfig& marching, const LabelField& head, const InstanceLabels& labels,
                                 int min_cluster_size, std::size_t cluster_samples, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<std::pair<std::size_t, int>> candidates;
  for (std::size_t v = 0; v < labels.views.size(); ++v)
    for (int p = 0; p < static_cast<int>(labels.ids[v].total()); ++p)
      if (labels.ids[v](p / labels.ids[v].cols, p % labels.ids[v].cols) > 0) candidates.emplace_back(v, p);
  std::shuffle(candidates.begin(), candidates.end(), random);
  candidates.resize(std::min(candidates.size(), cluster_samples));
  CameraRayCache cache;
  std::vector<Ray> rays;
  for (const auto& [v, p] : candidates)
    rays.push_back(pixelRay(*labels.views[v], cache.get(*labels.views[v]->camera), p, box));
  WeightedSamples samples;
  weightedSamples(radiance, occupancy, box, marching, rays, kMinimumSampleWeight, samples);
  Eigen::MatrixXf input, outputs;
  head.forward(samples.positions.data(), samples.geometry, input, outputs, nullptr);
  const int dims = head.outputs();
  PointMatrix embeddings = PointMatrix::Zero(static_cast<Eigen::Index>(rays.size()), dims);
  for (std::size_t r = 0; r < rays.size(); ++r)
    for (std::uint32_t s = samples.ray_begin[r]; s < samples.ray_begin[r + 1]; ++s)
      embeddings.row(static_cast<Eigen::Index>(r)) += samples.weights[s] * outputs.col(s).transpose();
  HdbscanOptions hdbscan_options;
  hdbscan_options.min_cluster_size = min_cluster_size;
  const HdbscanResult clusters = hdbscan(embeddings, hdbscan_options);
  const PointMatrix centroids = computeCentroids(embeddings, clusters.labels);
  Progress::message("train instance", std::to_string(clusters.cluster_count) + " building clusters from " +
                                          std::to_string(rays.size()) + " embeddings (HDBSCAN, min_cluster_size " +
                                          std::to_string(min_cluster_size) + ")");
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index c = 0; c < centroids.rows(); ++c) {
    nlohmann::json row = nlohmann::json::array();
    for (int d = 0; d < dims; ++d) row.push_back(centroids(c, d));
    out.push_back(row);
  }
  return out;
}

}  // namespace

void trainInstance(const Scene& scene, Run& run, const TrainOptions& options) {
  if (skipDone(run, "instance")) return;
  requireGeometry(run, "instance");
  nlohmann::json& record = run.stage("instance");
  if (!record.contains("field")) {
    InstanceTrainingConfig defaults;
    defaults.method = options.instance_method;
    if (options.iterations > 0) defaults.iterations = options.iterations;
    LabelFieldConfig field;
    field.outputs = defaults.method == InstanceMethod::Contrastive ? 8 : 64;
    const nlohmann::json overrides = stageOverrides(options, "instance");
    record["field"] = merged(field.toJson(), overrides.value("field", nlohmann::json::object()));
    record["training"] = merged(defaults.toJson(), overrides.value("training", nlohmann::json::object()));
    record["labels"] = options.instance_labels;
    record["semantic_labels"] = options.semantic_labels;
    record["cluster_min_size"] = options.cluster_min_size;
    record["cluster_samples"] = options.cluster_samples;
    record["status"] = "running";
    run.save();
  }
  const InstanceTrainingConfig config = InstanceTrainingConfig::fromJson(record.at("training"), {});
  const TrainedFields geometry = TrainedFields::load(run);
  auto head = makeLabelField(record, *geometry.radiance, run.box(), run.seed() + 20);
  std::unique_ptr<LabelField> slow;
  if (config.method == InstanceMethod::Contrastive)
    slow = makeLabelField(record, *geometry.radiance, run.box(), run.seed() + 20);
  const SemanticSource semantic = semanticSource(scene, run, record.at("semantic_labels").get<std::string>());
  const InstanceLabels labels =
      instanceLabels(scene, run, record.at("labels").get<std::string>(), semantic, scene.trainViews());
  InstanceTrainer trainer(labels, run.box(), *geometry.radiance, *geometry.occupancy, geometry.marching, *head,
                          slow.get(), config, run.seed() + 21);
  resume(run, "instance", trainer);
  const int min_cluster_size = record.value("cluster_min_size", options.cluster_min_size);
  const int cluster_samples = record.value("cluster_samples", options.cluster_samples);
  runStage(
      "instance", run, trainer, config.iterations, options,
      [](const LabelStepStatistics& s) {
        char note[64];
        std::snprintf(note, sizeof note, "loss %.4f", s.loss);
        return std::string(note);
      },
      [&](Checkpoint& checkpoint) {
        if (config.method == InstanceMethod::Contrastive)
          checkpoint.meta()["centroids"] = clusterEmbeddings(*geometry.radiance, *geometry.occupancy, run.box(), geometry.marching, *head, labels,
                                                             min_cluster_size, static_cast<std::size_t>(cluster_samples),
                                                             run.seed() + 22);
      });
}

}  // namespace aerial_lift
