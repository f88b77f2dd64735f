// aerial_lift classify train --out MODEL (--scene SCENE... | --points FILE...): a point classifier
// (random trees on geometric features, classify/) from classified clouds: synthetic scenes' dense
// clouds with their true classes, or LAS/LAZ/PLY clouds with their own.
// aerial_lift classify apply --model MODEL (SCENE --run RUN | --points FILE... --out RUN): every
// point of a scene's dense cloud, or of any cloud, classified, building ids from the building
// class, as the run's labelled points — which analyse, export and eval take as they take a query's.

#include <chrono>
#include <memory>

#include "aerial_lift/analytics/building_id_cleanup.h"
#include "aerial_lift/classify/cloud_classification.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/eval/confusion_matrix.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/ingest/classified_tiles.h"
#include "aerial_lift/lift/labelled_points.h"
#include "aerial_lift/lift/run_footprints.h"
#include "aerial_lift/lift/run_frame.h"
#include "aerial_lift/pointcloud/point_source.h"
#include "aerial_lift/scene/scene.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {
namespace fs = std::filesystem;

struct ClassifyTrainOptions {
  std::vector<std::string> scenes, points;
  std::string out, crs, class_map;
  std::size_t samples_per_class = 10000;
  std::uint64_t seed = 1;
  bool no_colour = false;
  PointFeatureOptions features;
  RandomForestOptions forest;
};

struct ClassifyApplyOptions {
  std::string model, scene, run, out, crs, class_map;
  std::vector<std::string> points;
};

nlohmann::json classCounts(const std::map<int, std::size_t>& counts, const ClassTable& classes) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [id, count] : counts) out[classes.info(id).name] = count;
  return out;
}

void requireColours(const PointClassifier& model, const PointChunk& cloud, const fs::path& source, const std::string& model_path) {
  if (model.featureOptions().colour && cloud.colors.size() != cloud.size())
    throw fileError(source, "has no colours, and " + model_path + " was trained with colour features (train with --no-colour)");
}

void train(const ClassifyTrainOptions& o) {
  if (o.scenes.empty() == o.points.empty()) throw Error("classify train: give --scene SCENE... or --points FILE...");
  if (o.samples_per_class == 0) throw Error("classify train: --samples-per-class must be positive");
  const ClassTable classes = ClassTable::defaults();
  PointFeatureOptions features = o.features;
  std::mt19937_64 rng(o.seed);
  TrainingSet set;
  nlohmann::json sources = nlohmann::json::array();
  const auto started = std::chrono::steady_clock::now();
  if (!o.points.empty()) {
    const ClassifiedCloud cloud = readClassifiedTiles({o.points.begin(), o.points.end()}, o.crs,
                                                      LasClassMap::fromTable(classes, o.class_map));
    features.colour = !o.no_colour && cloud.points.colors.size() == cloud.points.size();
    Progress::message("classify", "features of " + std::to_string(cloud.points.size()) + " points");
    const auto added = addTrainingPoints(set, cloud.points, features, o.samples_per_class, rng);
    sources.push_back({{"points", o.points}, {"crs", cloud.crs.code()}, {"samples", classCounts(added, classes)}});
  } else {
    features.colour = !o.no_colour;
    for (const std::string& folder : o.scenes)
      features.colour = features.colour && Scene::open(folder, {false}).openDensePoints()->hasColors();
    for (const std::string& folder : o.scenes) {
      const Scene scene = Scene::open(folder, {false});
      const PointChunk cloud = sceneTruthPoints(scene);
      Progress::message("classify", "features of " + std::to_string(cloud.size()) + " points of " + folder);
      const auto added = addTrainingPoints(set, cloud, features, o.samples_per_class, rng);
      sources.push_back({{"scene", fs::absolute(folder).lexically_normal().string()}, {"samples", classCounts(added, classes)}});
    }
  }
  Progress::message("classify", "training " + std::to_string(o.forest.trees) + " trees on " + std::to_string(set.classes.size()) +
                                    " points of " + std::to_string(set.features.cols) + " features");
  const PointClassifier model = PointClassifier::train(
      set, features, classes, o.forest, {{"sources", sources}, {"samples_per_class", o.samples_per_class}, {"seed", o.seed}});
  model.save(o.out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  Progress::message("classify", "model written to " + o.out + " (" + formatDuration(seconds) + ")");
}

// The agreement of the classes a cloud came with and the model's, where it came classified.
nlohmann::json agreement(const std::vector<std::uint8_t>& given, const PointChunk& classified, const ClassTable& classes) {
  ConfusionMatrix matrix(classes.count(), -1);  // every class counts, "unlabelled" (other) too
  matrix.add(classified.classes.data(), given.data(), given.size());
  nlohmann::json iou = nlohmann::json::object();
  for (int id = 0; id < classes.count(); ++id)
    if (matrix.truthCount(id) > 0) iou[classes.info(id).name] = 100.0 * matrix.iou(id);
  return {{"miou", 100.0 * matrix.meanIou()}, {"accuracy", 100.0 * matrix.accuracy()}, {"class_iou", iou}};
}

// Building ids from the class, the labelled points written and the stage recorded.
void finishRun(Run& run, PointChunk& cloud, const ClassTable& classes, nlohmann::json record) {
  const BuildingCleanupStatistics pieces = buildingIdsFromClass(cloud, classes.building(), classOnlyCleanupOptions());
  writeLabelledPoints(labelledPointsPath(run), cloud);
  std::map<int, std::size_t> counts;
  for (const std::uint8_t c : cloud.classes) ++counts[c];
  record["status"] = "done";
  record["points"] = cloud.size();
  record["classes"] = classCounts(counts, classes);
  record["buildings_from_class"] = pieces.buildings;
  run.stage("classify") = std::move(record);
  run.save();
  Progress::message("classify", std::to_string(pieces.buildings) + " separate buildings in the building-class points -> " +
                                    labelledPointsPath(run).string());
}

void apply(const ClassifyApplyOptions& o) {
  if (o.scene.empty() == o.points.empty()) throw Error("classify apply: give SCENE --run RUN, or --points FILE... --out RUN");
  const PointClassifier model = PointClassifier::load(o.model);
  nlohmann::json record = {{"model", fs::absolute(o.model).lexically_normal().string()}};
  if (!o.scene.empty()) {
    if (o.run.empty()) throw Error("classify apply SCENE: --run RUN is required");
    if (!o.out.empty() || !o.crs.empty() || !o.class_map.empty())
      throw Error("classify apply SCENE: --out, --crs and --class-map are for --points");
    const Scene scene = Scene::open(o.scene, {false});
    model.requireClasses(scene.classes(), o.model);
    PointChunk cloud = readAllPoints(*scene.openDensePoints());
    requireColours(model, cloud, scene.inventory().dense_path, o.model);
    Run run = Run::openOrCreate(o.run, scene, 1);
    const RunLock lock(run.folder());
    if (run.stageDone("query"))
      throw fileError(run.folder() / "run.json", "holds the fields' labelled points (query): classify into another run folder");
    classifyCloud(model, cloud);
    finishRun(run, cloud, scene.classes(), record);
    return;
  }
  if (o.out.empty()) throw Error("classify apply --points: --out RUN is required");
  if (!o.run.empty()) throw Error("classify apply --points: the run folder is --out");
  const ClassTable classes = ClassTable::defaults();
  model.requireClasses(classes, o.model);
  ClassifiedCloud cloud = readClassifiedTiles({o.points.begin(), o.points.end()}, o.crs,
                                              LasClassMap::fromTable(classes, o.class_map), TileClasses::optional);
  requireColours(model, cloud.points, o.points.front(), o.model);
  const std::vector<std::uint8_t> given = cloud.points.classes;
  nlohmann::json files = nlohmann::json::array();
  for (const ClassifiedTile& tile : cloud.tiles)
    files.push_back({{"path", fs::absolute(tile.path).lexically_normal().string()}, {"points", tile.points}, {"crs", tile.crs}});
  Run run = Run::openOrCreateForPoints(o.out, {{"points", files}, {"crs", cloud.crs.code()}, {"class_map", o.class_map}});
  const RunLock lock(run.folder());
  writeRunFrame(run, {*cloud.georeference, classes});
  recordCoverage(run, cloud.coverage);
  classifyCloud(model, cloud.points);
  const bool came_classified = cloud.las_codes.size() > 1 || (cloud.las_codes.size() == 1 && cloud.las_codes.begin()->first > 1);
  if (came_classified) {
    record["agreement_with_given_classes"] = agreement(given, cloud.points, classes);
    Progress::message("classify", "agreement with the classes the points came with: " +
                                      record["agreement_with_given_classes"]["class_iou"].dump() + " (IoU %)");
  }
  finishRun(run, cloud.points, classes, record);
}

void setupClassify(CLI::App& app, const GlobalOptions&) {
  CLI::App* classify = app.add_subcommand(
      "classify", "Classify point clouds without photos: random trees on geometric features (the 3-D baseline)");
  classify->require_subcommand(1);

  auto t = std::make_shared<ClassifyTrainOptions>();
  CLI::App* train_command = classify->add_subcommand("train", "Train a point classifier on classified clouds");
  train_command->add_option("--scene", t->scenes, "Synthetic scenes whose dense clouds' true classes train it")->check(CLI::ExistingDirectory);
  train_command->add_option("--points", t->points, "Classified LAS/LAZ/PLY tiles (read as one cloud) that train it")
      ->check(CLI::ExistingFile);
  train_command->add_option("--crs", t->crs, "CRS of --points when the files record none: EPSG:n or EPSG:h+v");
  train_command->add_option("--class-map", t->class_map, "LAS codes to classes beyond the defaults, e.g. \"9=ground\"");
  train_command->add_option("--out", t->out, "Model file to write (.yml.gz, .yml or .xml)")->required();
  train_command->add_option("--samples-per-class", t->samples_per_class, "Training points drawn per class and cloud");
  train_command->add_option("--trees", t->forest.trees, "Trees of the forest")->check(CLI::PositiveNumber);
  train_command->add_option("--max-depth", t->forest.max_depth, "Depth of a tree")->check(CLI::PositiveNumber);
  train_command->add_option("--voxels", t->features.voxel_sizes_m, "Voxel sizes (m) of the neighbourhood scales")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  train_command->add_option("--neighbours", t->features.neighbours, "Voxel cells per neighbourhood")->check(CLI::Range(3, 256));
  train_command->add_option("--ground-window", t->features.ground.max_window_m,
                            "Largest opening (m) of the ground filter: wider than the widest building")
      ->check(CLI::PositiveNumber);
  train_command->add_flag("--no-colour", t->no_colour, "No colour features (for clouds without colours; off anyway when a source has none)");
  train_command->add_option("--seed", t->seed, "Seed of the sampling and the forest");
  train_command->callback([t] {
    t->forest.seed = t->seed;
    train(*t);
  });

  auto a = std::make_shared<ClassifyApplyOptions>();
  CLI::App* apply_command = classify->add_subcommand("apply", "Classify a scene's dense cloud or any LAS/LAZ/PLY cloud into a run");
  apply_command->add_option("scene", a->scene, "Scene folder whose dense cloud is classified")->check(CLI::ExistingDirectory);
  apply_command->add_option("--run", a->run, "Run folder (of SCENE) the labelled points go to");
  apply_command->add_option("--points", a->points, "LAS/LAZ/PLY tiles to classify (read as one cloud; their own classes are compared)")
      ->check(CLI::ExistingFile);
  apply_command->add_option("--out", a->out, "Run folder the classified --points go to (created if missing)");
  apply_command->add_option("--crs", a->crs, "CRS of --points when the files record none: EPSG:n or EPSG:h+v");
  apply_command->add_option("--class-map", a->class_map, "LAS codes of --points to classes, for the comparison");
  apply_command->add_option("--model", a->model, "Model file of classify train")->required();
  apply_command->callback([a] { apply(*a); });
}

}  // namespace

AERIAL_LIFT_COMMAND(classify, setupClassify);

}  // namespace aerial_lift::cli
