#include "aerial_lift/field/field_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <random>
#include <unordered_map>

#include "aerial_lift/cluster/hdbscan.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/checkpoint.h"
#include "aerial_lift/field/weighted_samples.h"
#include "aerial_lift/field/geometry_trainer.h"
#include "aerial_lift/field/held_out_evaluation.h"
#include "aerial_lift/field/instance_prototypes.h"
#include "aerial_lift/field/label_sources.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/segment_sampling.h"
#include "aerial_lift/field/semantic_trainer.h"
#include "aerial_lift/field/spatial_split.h"
#include "aerial_lift/field/trained_fields.h"
#include "aerial_lift/field/training_pixels.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kFewestGeometryIterations = 600;
constexpr int kFewestLabelIterations = 200;

// Applies a stage's JSON overrides on top of its defaults.
nlohmann::json merged(nlohmann::json defaults, const nlohmann::json& overrides) {
  defaults.merge_patch(overrides);
  return defaults;
}

nlohmann::json stageOverrides(const TrainOptions& options, const char* stage) {
  return options.config.contains(stage) ? options.config.at(stage) : nlohmann::json::object();
}

// A stage's iteration count for this scene: --iters when given, else scaledIterations.
int stageIterations(const Scene& scene, const TrainOptions& options, const char* stage, int configured, int fewest) {
  if (options.iterations > 0) return options.iterations;
  double pixels = 0;
  for (const View* view : scene.trainViews()) pixels += double(view->width()) * view->height();
  const int iterations = scaledIterations(pixels, configured, fewest);
  if (iterations < configured)
    Progress::message(std::string("train ") + stage,
                      std::to_string(iterations) + " iterations for " + std::to_string(std::lround(pixels / 1000)) +
                          " k training pixels (" + std::to_string(configured) + " for " +
                          std::to_string(std::lround(kReferenceTrainingPixels / 1000)) + " k)");
  return iterations;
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

// The inputs a stage once begun is held to: the option that sets each, how the message names it,
// where the stage record keeps it ("training.method": nested) and its value in TrainOptions.
struct StageInput {
  const char* stage;
  const char* option;  // as the user gives it, e.g. "--semantic-labels"
  const char* named;   // in messages; booleans read on / off
  const char* key;
  nlohmann::json (*get)(const TrainOptions&);
  void (*set)(TrainOptions&, const nlohmann::json&);
};

const std::vector<StageInput>& stageInputs() {
  using json = nlohmann::json;
  static const std::vector<StageInput> inputs = {
      {"geometry", "--no-depth-prior", "the depth prior (--no-depth-prior)", "training.depth_prior",
       [](const TrainOptions& o) { return json(o.depth_prior); }, [](TrainOptions& o, const json& v) { v.get_to(o.depth_prior); }},
      {"semantic", "--semantic-labels", "--semantic-labels", "labels",
       [](const TrainOptions& o) { return json(o.semantic_labels); }, [](TrainOptions& o, const json& v) { v.get_to(o.semantic_labels); }},
      {"instance", "--instance-labels", "--instance-labels", "labels",
       [](const TrainOptions& o) { return json(o.instance_labels); }, [](TrainOptions& o, const json& v) { v.get_to(o.instance_labels); }},
      {"instance", "--semantic-labels", "--semantic-labels", "semantic_labels",
       [](const TrainOptions& o) { return json(o.semantic_labels); }, [](TrainOptions& o, const json& v) { v.get_to(o.semantic_labels); }},
      {"instance", "--instance-method", "--instance-method", "training.method",
       [](const TrainOptions& o) { return json(instanceMethodName(o.instance_method)); },
       [](TrainOptions& o, const json& v) { o.instance_method = instanceMethodFromName(v.get<std::string>()); }},
  };
  return inputs;
}

// The value the stage record keeps for the input; null when the record (or an older one) has none.
nlohmann::json recordedInput(const Run& run, const StageInput& input) {
  const nlohmann::json* record = run.findStage(input.stage);
  if (!record) return nullptr;
  const std::string key = input.key;
  const std::size_t dot = key.find('.');
  const nlohmann::json* holder = record;
  if (dot != std::string::npos) {
    const auto outer = record->find(key.substr(0, dot));
    if (outer == record->end()) return nullptr;
    holder = &*outer;
  }
  const auto recorded = holder->find(dot == std::string::npos ? key : key.substr(dot + 1));
  return recorded == holder->end() ? nlohmann::json(nullptr) : *recorded;
}

// Asking a stage once begun for other inputs is an Error naming the option, rather than "already
// done" with the old field (or a resumed field on mixed inputs).
void requireRecordedInputs(const Run& run, const std::string& stage, const TrainOptions& options) {
  for (const StageInput& input : stageInputs()) {
    if (input.stage != stage) continue;
    const nlohmann::json recorded = recordedInput(run, input), wanted = input.get(options);
    if (recorded.is_null() || recorded == wanted) continue;
    const auto text = [](const nlohmann::json& value) {
      return value.is_string() ? value.get<std::string>() : value.is_boolean() ? std::string(value ? "on" : "off") : value.dump();
    };
    throw fileError(run.folder() / "run.json",
                    "the " + stage + " stage was trained with " + input.named + " " + text(recorded) + ", not " +
                        text(wanted) + ": train other inputs in a new --run (--geometry-from " + run.folder().string() +
                        " keeps this geometry)");
  }
}

bool skipDone(const Run& run, const char* stage) {
  if (!run.stageDone(stage)) return false;
  Progress::message(std::string("train ") + stage, "already done (" + run.checkpointPath(stage).string() + ")");
  return true;
}

void trainGeometryStage(const Scene& scene, Run& run, const TrainOptions& options) {
  nlohmann::json& record = run.stage("geometry");
  if (!record.contains("field")) {
    GeometryTrainingConfig defaults;
    defaults.depth_prior = options.depth_prior;
    defaults.iterations = stageIterations(scene, options, "geometry", defaults.iterations, kFewestGeometryIterations);
    const nlohmann::json overrides = stageOverrides(options, "geometry");
    RadianceFieldConfig field;
    field.appearance_images = static_cast<int>(scene.trainViews().size());
    record["field"] = merged(field.toJson(), overrides.value("field", nlohmann::json::object()));
    nlohmann::json names = nlohmann::json::array();
    for (const View* view : scene.trainViews()) names.push_back(view->name);
    record["appearance_images"] = names;
    record["training"] = merged(defaults.toJson(), overrides.value("training", nlohmann::json::object()));
    record["status"] = "running";
    run.save();
  }
  const GeometryTrainingConfig config = geometryTrainingConfig(record);
  auto field = makeRadianceField(record, run.box(), run.seed());
  auto occupancy = makeOccupancyGrid(record, run.box());
  TrainingPixelsOptions pixel_options;
  pixel_options.depth = config.depth_prior;
  if (run.clipsPixelsToBox()) pixel_options.region = run.box();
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

// Quality where there is no ground truth: the held-out photos, into the geometry stage's record.
void evaluateGeometry(const Scene& scene, Run& run) {
  const nlohmann::json held_out = evaluateHeldOutViews(
      scene, TrainedFields::load(run), run.clipsPixelsToBox() ? std::optional<SceneBox>(run.box()) : std::nullopt);
  if (held_out.empty()) return;
  run.stage("geometry")["held_out"] = held_out;
  run.save();
  const nlohmann::json &fitted = held_out["psnr_right_half_fitted_code"], &nearest = held_out["psnr_nearest_code"];
  char fitted_text[64] = "no appearance codes", nearest_text[64] = "";
  if (fitted.is_number()) std::snprintf(fitted_text, sizeof fitted_text, "%.2f dB (code fitted on the left half)", fitted.get<double>());
  if (nearest.is_number()) std::snprintf(nearest_text, sizeof nearest_text, ", %.2f dB (nearest training photo's code)", nearest.get<double>());
  char summary[320];
  std::snprintf(summary, sizeof summary,
                "%d held-out photos: PSNR %.2f dB (mean appearance code)%s; right halves %.2f dB (mean code), %s; "
                "rendered depth vs %d SfM points: median %.3f m",
                held_out["views"].get<int>(), held_out["psnr_mean_code"].get<double>(), nearest_text,
                held_out["psnr_right_half_mean_code"].get<double>(), fitted_text, held_out["sfm_depth_points"].get<int>(),
                held_out["sfm_depth_error_median_m"].get<double>());
  Progress::message("train geometry", summary);
}

}  // namespace

TrainOptions withRecordedInputs(const Run& run, const std::string& stage, TrainOptions options,
                                const std::function<bool(const std::string& option)>& given) {
  for (const StageInput& input : stageInputs()) {
    if (input.stage != stage || given(input.option)) continue;
    const nlohmann::json recorded = recordedInput(run, input);
    if (!recorded.is_null()) input.set(options, recorded);
  }
  return options;
}

int scaledIterations(double training_pixels, int configured, int fewest) {
  const int scaled = static_cast<int>(std::lround(configured * training_pixels / kReferenceTrainingPixels));
  return std::clamp(scaled, std::min(fewest, configured), configured);
}

void trainGeometry(const Scene& scene, Run& run, const TrainOptions& options) {
  requireRecordedInputs(run, "geometry", options);
  if (run.stageDone("geometry") && run.findStage("geometry")->contains("held_out")) {
    skipDone(run, "geometry");
    return;
  }
  if (!run.stageDone("geometry")) trainGeometryStage(scene, run, options);
  evaluateGeometry(scene, run);  // also after an evaluation that failed on the way
}

void trainSemantic(const Scene& scene, Run& run, const TrainOptions& options) {
  requireRecordedInputs(run, "semantic", options);
  if (skipDone(run, "semantic")) return;
  requireGeometry(run, "semantic");
  nlohmann::json& record = run.stage("semantic");
  if (!record.contains("field")) {
    LabelFieldConfig field;
    field.outputs = scene.classes().count();
    LabelTrainingConfig defaults;
    defaults.iterations = stageIterations(scene, options, "semantic", defaults.iterations, kFewestLabelIterations);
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
  if (run.clipsPixelsToBox()) pixel_options.region = run.box();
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

// The building prototypes of a trained instance field, from its rendered outputs at supervised
// (building) pixels of the training views, sampled per segment. Contrastive Lift: HDBSCAN over the
// embeddings. Linear assignment: each slot's pixels, split into the pieces that touch on the ground
// plan. A prototype keeps its cluster's mean output and the extent of its surface points.
nlohmann::json buildingPrototypes(const TrainedFields& geometry, const SceneBox& box, const LabelField& head,
                                  InstanceMethod method, const InstanceLabels& labels, int min_cluster_size,
                                  std::size_t cluster_samples, std::uint64_t seed) {
  constexpr double kExtentMargin = 2.0;  // metres around a cluster's surface points
  constexpr double kPieceCell = 2.0;     // metres: ground-plan cells of the slot pieces
  std::mt19937_64 random(seed);
  const std::vector<ViewPixel> candidates = segmentStratifiedPixels(labels.ids, cluster_samples, random);
  CameraRayCache cache;
  std::vector<Ray> rays;
  for (const ViewPixel& c : candidates)
    rays.push_back(pixelRay(*labels.views[c.view], cache.get(*labels.views[c.view]->camera), c.pixel, box));
  WeightedSamples samples;
  weightedSamples(*geometry.radiance, *geometry.occupancy, box, geometry.marching, rays, kMinimumSampleWeight, samples);
  Eigen::MatrixXf input, outputs;
  head.forward(samples.positions.data(), samples.geometry, input, outputs, nullptr);
  // Rays that met no surface have neither an output nor a place: left out.
  std::vector<std::size_t> hits;
  for (std::size_t r = 0; r < rays.size(); ++r)
    if (samples.ray_begin[r + 1] > samples.ray_begin[r]) hits.push_back(r);
  PointMatrix rendered = PointMatrix::Zero(static_cast<Eigen::Index>(hits.size()), head.outputs());
  std::vector<Eigen::Vector2d> surface_xy(hits.size());
  for (std::size_t k = 0; k < hits.size(); ++k) {
    rendered.row(static_cast<Eigen::Index>(k)) = compositeAlongRay(samples, outputs, hits[k]).transpose();
    surface_xy[k] = box.toEnu(surfacePoint(samples, hits[k])).head<2>();
  }
  // The prototypes are means of what the query compares (linear assignment: probabilities, never logits).
  for (Eigen::Index k = 0; k < rendered.rows(); ++k) {
    auto row = rendered.row(k);
    row = comparableInstanceOutput(method, row.data(), head.outputs()).transpose();
  }
  std::vector<int> clusters;
  std::string how;
  if (labels.consistent_across_views) {
    // Ids that are the same in every view name the buildings themselves: one prototype per id
    // (the mean of its pixels' outputs), so that no clustering can split a roof or join two.
    std::unordered_map<int, int> cluster_of_id;
    clusters.resize(hits.size());
    for (std::size_t k = 0; k < hits.size(); ++k) {
      const ViewPixel& c = candidates[hits[k]];
      const cv::Mat1i& ids = labels.ids[c.view];
      const int id = ids(c.pixel / ids.cols, c.pixel % ids.cols);
      clusters[k] = cluster_of_id.try_emplace(id, static_cast<int>(cluster_of_id.size())).first->second;
    }
    clusters = splitGroupsSpatially(surface_xy, clusters, kPieceCell, min_cluster_size);
    how = "one per id of the labels, split on the ground plan";
  } else if (method == InstanceMethod::Contrastive) {
    HdbscanOptions hdbscan_options;
    hdbscan_options.min_cluster_size = min_cluster_size;
    // A cluster of embeddings may hold buildings far apart whose embeddings the loss never had to
    // tell apart (they share no view): each cluster is split into its pieces on the ground plan.
    clusters = splitGroupsSpatially(surface_xy, hdbscan(rendered, hdbscan_options).labels, kPieceCell, min_cluster_size);
    how = "HDBSCAN of the embeddings, split on the ground plan";
  } else {
    std::vector<int> slots(hits.size());
    for (std::size_t k = 0; k < hits.size(); ++k) rendered.row(static_cast<Eigen::Index>(k)).maxCoeff(&slots[k]);
    clusters = splitGroupsSpatially(surface_xy, slots, kPieceCell, min_cluster_size);
    how = "slots split on the ground plan";
  }
  const InstancePrototypes prototypes = InstancePrototypes::fromClusters(rendered, surface_xy, clusters, kExtentMargin);
  Progress::message("train instance", std::to_string(prototypes.size()) + " buildings from " +
                                          std::to_string(hits.size()) + " pixels (" + how + ", at least " +
                                          std::to_string(min_cluster_size) + " pixels each)");
  return prototypes.toJson();
}

}  // namespace

void trainInstance(const Scene& scene, Run& run, const TrainOptions& options) {
  requireRecordedInputs(run, "instance", options);
  if (skipDone(run, "instance")) return;
  requireGeometry(run, "instance");
  nlohmann::json& record = run.stage("instance");
  if (!record.contains("field")) {
    InstanceTrainingConfig defaults;
    defaults.method = options.instance_method;
    defaults.iterations = stageIterations(scene, options, "instance", defaults.iterations, kFewestLabelIterations);
    LabelFieldConfig field;
    field.outputs = defaults.method == InstanceMethod::Contrastive ? 8 : 128;  // embedding dims : slots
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
        checkpoint.meta()["prototypes"] =
            buildingPrototypes(geometry, run.box(), *head, config.method, labels, min_cluster_size,
                               static_cast<std::size_t>(cluster_samples), run.seed() + 22);
      });
}

}  // namespace aerial_lift
