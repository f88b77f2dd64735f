#include "aerial_lift/synth/synth_scene.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <memory>

#include <Eigen/Geometry>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/geo/georeference.h"
#include "aerial_lift/pointcloud/ply_writer.h"
#include "aerial_lift/scene/colmap_model_io.h"
#include "aerial_lift/scene/depth_map.h"
#include "aerial_lift/synth/buildings_geojson.h"
#include "aerial_lift/synth/city_generator.h"
#include "aerial_lift/synth/city_json.h"
#include "aerial_lift/synth/hash_random.h"
#include "aerial_lift/synth/label_noise.h"
#include "aerial_lift/synth/model_frame.h"
#include "aerial_lift/synth/mvs_simulation.h"
#include "aerial_lift/synth/renderer.h"
#include "aerial_lift/synth/survey.h"

namespace aerial_lift {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kPlyChunk = 65536;

std::string stemOf(const std::string& name) { return fs::path(name).replace_extension("").string(); }

Georeference makeGeoreference(const GeodeticPoint& origin, const Similarity3& model_to_enu, const fs::path& out) {
  nlohmann::json rotation = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    rotation.push_back({model_to_enu.rotation(r, 0), model_to_enu.rotation(r, 1), model_to_enu.rotation(r, 2)});
  const Eigen::Vector3d& t = model_to_enu.translation;
  const nlohmann::json geo = {
      {"origin", {{"lat", origin.lat}, {"lon", origin.lon}, {"height", origin.height}}},
      {"model_to_enu", {{"scale", model_to_enu.scale}, {"rotation", rotation}, {"translation", {t.x(), t.y(), t.z()}}}}};
  return Georeference::fromJson(geo, (out / "geo.json").string());
}

std::vector<std::uint8_t> greyFlatRoofs(const City& city) {
  std::vector<std::uint8_t> grey(city.buildings.size() + 1, 0);
  for (const CityBuilding& b : city.buildings) grey[b.id] = b.grey_roof && b.roof_shape == RoofShape::Flat;
  return grey;
}

// The model-frame pose and noise key of a survey image.
struct ModelView {
  CameraPose pose;
  std::uint64_t noise_key = 0;
};

ModelView modelView(const Survey& survey, const SurveyImage& image, const Similarity3& model_to_enu) {
  ModelView view;
  view.pose = enuPoseToModel(model_to_enu, image.rotation, image.center);
  const Camera& camera = survey.cameras[static_cast<std::size_t>(image.rig_camera)];
  view.noise_key = cameraNoiseKey(image.name, camera.width, camera.height, camera.fx(), camera.fy(), camera.cx(),
                                  camera.cy(), view.pose.rotation, view.pose.translation);
  return view;
}

void writeSparseModel(const fs::path& folder, const Survey& survey, const std::vector<ModelView>& model_views,
                      const std::vector<SparsePoint>& points, const Georeference& geo) {
  SparseModel model;
  for (const Camera& camera : survey.cameras) model.cameras[camera.id] = camera;
  for (std::size_t k = 0; k < survey.images.size(); ++k) {
    Image image;
    image.id = static_cast<std::uint32_t>(k + 1);
    image.name = survey.images[k].name;
    image.camera_id = static_cast<std::uint32_t>(survey.images[k].rig_camera + 1);
    image.rotation = Eigen::Quaterniond(model_views[k].pose.rotation).normalized();
    image.translation = model_views[k].pose.translation;
    model.images[image.id] = std::move(image);
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    Point3D point;
    point.id = k + 1;
    point.xyz = geo.enuToModel(points[k].position);
    point.color = points[k].color;
    point.error = points[k].error;
    for (const SparseObservation& o : points[k].observations) {
      Image& image = model.images.at(static_cast<std::uint32_t>(o.view + 1));
      point.track.push_back({image.id, static_cast<std::uint32_t>(image.observations.size())});
      image.observations.push_back({o.xy, point.id});
    }
    model.points[point.id] = std::move(point);
  }
  writeSparseModelText(model, folder);
}

// dense.ply (model frame: x y z nx ny nz red green blue) and gt/points.ply (same order: x y z class
// building_id).
void writeDenseClouds(const fs::path& root, const std::vector<DensePoint>& cloud, const Georeference& geo) {
  PlyLayout dense_layout;
  dense_layout.normals = dense_layout.colors = true;
  PlyLayout truth_layout;
  truth_layout.classes = truth_layout.building_ids = true;
  PlyPointWriter dense(root / "dense.ply", dense_layout, cloud.size(), {"aerial_lift synth: fused MVS cloud, model frame"});
  PlyPointWriter truth(root / "gt" / "points.ply", truth_layout, cloud.size(),
                       {"aerial_lift synth: true class and building id of dense.ply's points, same order"});
  const Eigen::Matrix3f to_model = geo.modelToEnuTransform().rotation.transpose().cast<float>();
  for (std::size_t start = 0; start < cloud.size(); start += kPlyChunk) {
    const std::size_t end = std::min(cloud.size(), start + kPlyChunk);
    PointChunk a, b;
    for (std::size_t k = start; k < end; ++k) {
      const DensePoint& p = cloud[k];
      const Eigen::Vector3d x = geo.enuToModel(p.position);
      a.positions.push_back(x);
      a.normals.push_back(to_model * p.normal);
      a.colors.push_back(p.color);
      b.positions.push_back(x);
      b.classes.push_back(p.semantic_class);
      b.building_ids.push_back(p.building_id);
    }
    dense.write(a);
    truth.write(b);
  }
  dense.commit();
  truth.commit();
}

void writeSplit(const fs::path& path, const Survey& survey) {
  nlohmann::json train = nlohmann::json::array(), test = nlohmann::json::array();
  for (std::size_t k = 0; k < survey.images.size(); ++k) (k % 8 == 0 ? test : train).push_back(survey.images[k].name);
  writeJsonFile(path, {{"train", train}, {"test", test}});
}

cv::Mat1f toModelUnits(const cv::Mat1f& metres, double metres_per_unit) { return metres / metres_per_unit; }

}  // namespace

void requireReplaceableSceneFolder(const fs::path& folder) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) return;
  if (!fs::is_directory(folder, ec)) throw fileError(folder, "exists and is not a folder");
  if (fs::is_empty(folder, ec)) return;
  bool previous_synth = false;
  try {
    const nlohmann::json city = readJsonFile(folder / "gt" / "city.json");
    previous_synth = city.is_object() && city.contains("generator") && city["generator"] == kSynthGeneratorName;
  } catch (const Error&) {
  }
  if (!previous_synth)
    throw fileError(folder, "is not empty and is not a previous synth output (no gt/city.json written by synth); "
                            "refusing to overwrite it");
}

SynthSummary generateSyntheticScene(const SynthOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const SynthPreset preset = synthPreset(options.preset);
  LabelNoiseModel noise =
      options.noise_file.empty() ? LabelNoiseModel{} : LabelNoiseModel::fromJsonFile(options.noise_file);
  if (!options.sam_style.empty()) noise = noise.withSamStyle(options.sam_style);
  if (options.out.empty()) throw Error("synth: no output folder given");
  requireReplaceableSceneFolder(options.out);
  const Similarity3 model_to_enu = syntheticModelToEnu(options.seed);
  const Georeference geo = makeGeoreference(options.origin, model_to_enu, options.out);
  const double metres_per_unit = model_to_enu.scale;

  const City city = generateCity(preset, options.seed);
  const Survey survey = planSurvey(preset, options.seed);
  const std::vector<std::uint8_t> grey_flat = greyFlatRoofs(city);
  std::vector<ModelView> model_views;
  for (const SurveyImage& image : survey.images) model_views.push_back(modelView(survey, image, model_to_enu));

  SynthSummary summary;
  summary.images = static_cast<int>(survey.images.size());
  summary.width = preset.width;
  summary.height = preset.height;
  summary.buildings = city.buildings.size();
  summary.trees = city.trees.size();
  summary.cars = city.cars.size();

  const fs::path parent = options.out.parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  writeDirectoryAtomically(options.out, [&](const fs::path& root) {
    for (const char* folder : {"images", "sparse", "depth", "labels/semantic", "labels/sam", "gt/semantic",
                               "gt/instance", "gt/depth"})
      fs::create_directories(root / folder);
    const CityRenderer renderer(city);
    summary.triangles = renderer.tracer().mesh().size();
    Progress::message("synth", preset.name + " preset, seed " + std::to_string(options.seed) + ": " +
                                   std::to_string(city.buildings.size()) + " buildings, " +
                                   std::to_string(city.trees.size()) + " trees, " + std::to_string(city.cars.size()) +
                                   " cars, " + std::to_string(summary.triangles) + " triangles");
    std::vector<std::unique_ptr<RayTable>> tables;
    for (const Camera& camera : survey.cameras) tables.push_back(std::make_unique<RayTable>(camera, preset.samples_per_side));

    std::vector<MvsView> views(survey.images.size());
    std::atomic<std::uint64_t> holes{0};
    {
      Progress progress("rendering", survey.images.size(), "views");
      tbb::parallel_for(std::size_t{0}, survey.images.size(), [&](std::size_t k) {
        const SurveyImage& image = survey.images[k];
        const TraceCamera camera = survey.traceCamera(image);
        const RayTable& rays = *tables[static_cast<std::size_t>(image.rig_camera)];
        CityRendering rendered = renderer.render(camera, rays);
        const std::string stem = stemOf(image.name);
        const std::uint64_t key = model_views[k].noise_key;
        const cv::Mat1b semantic = simulateSemanticLabels(rendered.truth, grey_flat, noise, options.seed, key);
        const cv::Mat1w sam = simulateSamMasks(rendered.truth, noise, options.seed, key);
        const cv::Mat1f mvs_depth =
            simulateMvsDepth(rendered.truth.depth, rendered.rgb, hashKey(options.seed, RandomStream::DepthNoise, {key}));
        holes += static_cast<std::uint64_t>(mvs_depth.total() - static_cast<std::size_t>(cv::countNonZero(mvs_depth)));
        writeRgbImage(root / "images" / image.name, rendered.rgb);
        writeColmapDepthMap(root / "depth" / (image.name + ".geometric.bin"), toModelUnits(mvs_depth, metres_per_unit));
        writeColmapDepthMap(root / "gt" / "depth" / (image.name + ".geometric.bin"),
                            toModelUnits(rendered.truth.depth, metres_per_unit));
        writeImage(root / "gt" / "semantic" / (stem + ".png"), rendered.truth.classes);
        writeImage(root / "gt" / "instance" / (stem + ".png"), rendered.truth.buildings);
        writeImage(root / "labels" / "semantic" / (stem + ".png"), semantic);
        writeImage(root / "labels" / "sam" / (stem + ".png"), sam);
        MvsView& view = views[k];
        view.camera = &survey.cameras[static_cast<std::size_t>(image.rig_camera)];
        view.rays = &rays;
        view.rotation = image.rotation;
        view.center = image.center;
        view.true_depth = rendered.truth.depth;
        view.mvs_depth = mvs_depth;
        view.image = rendered.rgb;
        view.classes = rendered.truth.classes;
        view.buildings = rendered.truth.buildings;
        view.normals = rendered.truth.normals;
        progress.advance();
      });
    }
    summary.depth_hole_fraction =
        static_cast<double>(holes.load()) / (static_cast<double>(preset.width) * preset.height * survey.images.size());

    const std::vector<SparsePoint> sparse = simulateSparsePoints(views, preset.sparse_points_per_view, options.seed);
    writeSparseModel(root / "sparse", survey, model_views, sparse, geo);
    summary.sparse_points = sparse.size();
    const std::vector<DensePoint> dense = fuseDenseCloud(views, preset.dense_stride, preset.nadirGsd(), options.seed);
    writeDenseClouds(root, dense, geo);
    summary.dense_points = dense.size();

    writeJsonFile(root / "geo.json", geo.toJson());
    writeSplit(root / "split.json", survey);
    writeCityJson(root / "gt" / "city.json", city);
    writeJsonFile(root / "gt" / "noise.json", noise.toJson());
    writeBuildingsGeoJson(root / "gt" / "buildings.geojson", city, geo);
  });
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace aerial_lift
