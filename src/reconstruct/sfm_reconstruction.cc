#include "aerial_lift/reconstruct/sfm_reconstruction.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <map>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/geo/geoid.h"
#include "aerial_lift/geo/georeference.h"
#include "aerial_lift/reconstruct/colmap_runner.h"
#include "aerial_lift/reconstruct/photo_import.h"
#include "aerial_lift/scene/colmap_model_io.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kExhaustiveBlock = 50;       // COLMAP's exhaustive matcher works in blocks of 50 images
constexpr double kSpatialRadiusM = 500.0;  // spatial matching: neighbours within this (GPS)
constexpr int kSpatialNeighbours = 50;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Removes the partial scene unless the reconstruction completes.
struct PartialFolder {
  fs::path path;
  bool keep = false;
  ~PartialFolder() {
    std::error_code ec;
    if (!keep) fs::remove_all(path, ec);
  }
};

// "scene/" and "./scene" name the folder "scene" itself.
fs::path folderPath(const fs::path& path) {
  const fs::path normal = path.lexically_normal();
  return normal.has_filename() ? normal : normal.parent_path();
}

std::string threads(const ReconstructOptions& options) { return std::to_string(options.threads > 0 ? options.threads : -1); }

void extractFeatures(const ColmapRunner& colmap, const fs::path& database, const fs::path& images,
                     const std::vector<SurveyPhoto>& photos, const ReconstructOptions& options) {
  std::map<std::string, std::vector<std::string>> bodies;
  for (const SurveyPhoto& photo : photos) bodies[photo.camera].push_back(photo.name);
  int body = 0;
  for (const auto& [camera, names] : bodies) {
    const fs::path list = database.parent_path() / ("camera_" + std::to_string(++body) + ".txt");
    std::ofstream(list) << [&] {
      std::string text;
      for (const std::string& name : names) text += name + "\n";
      return text;
    }();
    Progress::message("reconstruct", "camera " + std::to_string(body) + ": " + camera + ", " + std::to_string(names.size()) + " photos");
    colmap.run("feature_extractor",
               {{"database_path", database.string()}, {"image_path", images.string()}, {"image_list_path", list.string()},
                {"ImageReader.single_camera", "1"}, {"ImageReader.camera_model", options.camera_model},
                {"SiftExtraction.use_gpu", "0"}, {"SiftExtraction.num_threads", threads(options)},
                {"SiftExtraction.max_num_features", std::to_string(options.max_features)}},
               "features (camera " + std::to_string(body) + ")", names.size(), "photos", "Processed file \\[(\\d+)/");
  }
}

std::string matchFeatures(const ColmapRunner& colmap, const fs::path& database, std::size_t photos, std::size_t with_gps,
                          const ReconstructOptions& options) {
  std::string matcher = options.matcher;
  if (matcher == "auto")
    matcher = photos <= static_cast<std::size_t>(options.exhaustive_limit) ? "exhaustive"
              : with_gps * 2 >= photos                                     ? "spatial"
                                                                            : "sequential";
  if (matcher == "spatial" && with_gps < photos / 2)
    throw Error("spatial matching needs the photos' GPS, and only " + std::to_string(with_gps) + " of " +
                std::to_string(photos) + " have it: use --matcher exhaustive or sequential");
  const ColmapOptions common = {{"database_path", database.string()}, {"SiftMatching.use_gpu", "0"},
                                {"SiftMatching.num_threads", threads(options)}};
  ColmapOptions step = common;
  if (matcher == "exhaustive") {
    const std::size_t blocks = (photos + kExhaustiveBlock - 1) / kExhaustiveBlock;
    colmap.run("exhaustive_matcher", step, "matching (exhaustive)", blocks * blocks, "blocks", "(Matching block) \\[");
  } else if (matcher == "spatial") {
    step.insert(step.end(), {{"SpatialMatching.is_gps", "1"},
                             {"SpatialMatching.max_num_neighbors", std::to_string(kSpatialNeighbours)},
                             {"SpatialMatching.max_distance", std::to_string(kSpatialRadiusM)}});
    colmap.run("spatial_matcher", step, "matching (spatial, GPS)", photos, "photos", "Matching image \\[(\\d+)/");
  } else if (matcher == "sequential") {
    colmap.run("sequential_matcher", step, "matching (sequential)", photos, "photos", "Matching image \\[(\\d+)/");
  } else {
    throw Error("unknown matcher \"" + matcher + "\" (auto, exhaustive, spatial or sequential)");
  }
  return matcher;
}

// The model of the mapper's output with the most registered images, and its folder.
struct MapperModel {
  SparseModel model;
  fs::path folder;
  std::size_t models = 0;  // how many the mapper wrote
};

MapperModel largestModel(const fs::path& sparse) {
  MapperModel best;
  if (fs::is_directory(sparse))
    for (const auto& entry : fs::directory_iterator(sparse)) {
      if (!entry.is_directory() || !fs::exists(entry.path() / "images.bin")) continue;
      ++best.models;
      SparseModel model = readSparseModelBinary(entry.path());
      if (model.images.size() > best.model.images.size()) best.model = std::move(model), best.folder = entry.path();
    }
  return best;
}

// Upright placement without GPS: the mean viewing direction of the photos points down, the camera
// centres' centroid at the origin; scale and heading stay the model's.
Similarity3 uprightPlacement(const SparseModel& model) {
  Eigen::Vector3d viewing = Eigen::Vector3d::Zero(), centroid = Eigen::Vector3d::Zero();
  for (const auto& [id, image] : model.images) {
    viewing += image.rotationMatrix().transpose() * Eigen::Vector3d::UnitZ();
    centroid += image.center();
  }
  centroid /= static_cast<double>(model.images.size());
  Similarity3 placement;
  placement.rotation = Eigen::Quaterniond::FromTwoVectors(viewing.normalized(), -Eigen::Vector3d::UnitZ()).toRotationMatrix();
  placement.translation = -(placement.rotation * centroid);
  return placement;
}

nlohmann::json modelFigures(const SparseModel& model) {
  const std::size_t observations = observationCount(model);
  return {{"registered", model.images.size()},
          {"cameras", model.cameras.size()},
          {"points", model.points.size()},
          {"observations", observations},
          {"mean_reprojection_error_px", meanReprojectionError(model)},
          {"mean_track_length", model.points.empty() ? 0.0 : double(observations) / model.points.size()}};
}

// The photos' GPS positions with ellipsoidal heights: EXIF altitudes are above sea level (EGM96),
// converted where PROJ has the geoid (the note says which).
std::vector<GeodeticPoint> ellipsoidalPositions(const std::vector<GeodeticPoint>& positions, std::string& note) {
  const auto converted = seaLevelToEllipsoidal(positions);
  if (!converted) {
    note = "GPS altitudes taken as ellipsoidal heights (PROJ has no EGM96 geoid grid, egm96_15.gtx)";
    return positions;
  }
  double offset = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) offset += (*converted)[i].height - positions[i].height;
  char text[160];
  std::snprintf(text, sizeof text, "GPS altitudes (above sea level, EGM96) converted to ellipsoidal heights: geoid %+.2f m",
                positions.empty() ? 0.0 : offset / positions.size());
  note = text;
  return *converted;
}

GeodeticPoint meanPosition(const std::vector<GeodeticPoint>& positions) {
  GeodeticPoint mean;
  for (const GeodeticPoint& p : positions) mean.lat += p.lat, mean.lon += p.lon, mean.height += p.height;
  const double n = static_cast<double>(positions.size());
  return {mean.lat / n, mean.lon / n, mean.height / n};
}

// The model placed upright at `origin`, its scale and heading unknown: its exports stay in ENU.
Georeference uprightGeoreference(const SparseModel& model, const GeodeticPoint& origin, const std::string& why) {
  Georeference georeference = Georeference::fromModelToEnu(origin, uprightPlacement(model), localEnuCrs(origin));
  georeference.setProvenance({{"method", "upright"}, {"scale_known", false}, {"note", why}});
  // A warning, not progress: shown under --quiet too.
  std::fprintf(stderr, "reconstruct: warning: %s: the model is placed upright at the origin; its scale (model units, not "
                       "metres) and heading are unknown, and it exports in local ENU\n", why.c_str());
  return georeference;
}

// The georeference from the GPS of the registered photos, or upright placement where it cannot be.
Georeference georeferenceModel(const SparseModel& model, const std::vector<SurveyPhoto>& photos,
                               const ReconstructOptions& options) {
  std::map<std::string, const SurveyPhoto*> by_name;
  for (const SurveyPhoto& photo : photos) by_name[photo.name] = &photo;
  std::vector<Eigen::Vector3d> centres;
  std::vector<GeodeticPoint> positions, all_positions;
  const auto sea_level = [&](GeodeticPoint gps) {
    gps.height += options.altitude_offset_m;
    return gps;
  };
  for (const SurveyPhoto& photo : photos)
    if (photo.metadata.gps) all_positions.push_back(sea_level(*photo.metadata.gps));
  for (const auto& [id, image] : model.images) {
    const auto found = by_name.find(image.name);
    if (found == by_name.end() || !found->second->metadata.gps) continue;
    centres.push_back(image.center());
    positions.push_back(sea_level(*found->second->metadata.gps));
  }
  std::string heights;
  positions = ellipsoidalPositions(positions, heights);
  const GeodeticPoint origin = options.origin             ? *options.origin
                               : !positions.empty()       ? meanPosition(positions)
                                                          : meanPosition(ellipsoidalPositions(all_positions, heights));
  if (positions.size() < 3)
    return uprightGeoreference(model, origin, std::to_string(positions.size()) + " registered photos have GPS (3 needed)");
  const Georeference frame = Georeference::atOrigin(origin.lat, origin.lon, origin.height);
  std::vector<Eigen::Vector3d> enu;
  for (const GeodeticPoint& p : positions) enu.push_back(frame.geodeticToEnu(p));
  GpsAlignment alignment;
  try {
    alignment = alignToGps(centres, enu, options.gps);
  } catch (const Error& e) {
    return uprightGeoreference(model, origin, std::string("the GPS gives no georeference (") + e.what() + ")");
  }
  std::size_t inliers = 0;
  for (bool inlier : alignment.inlier) inliers += inlier;
  Georeference georeference = Georeference::fromModelToEnu(origin, alignment.model_to_enu);
  georeference.setProvenance({{"method", "gps"},
                              {"photos_with_gps", positions.size()},
                              {"inliers", inliers},
                              {"median_residual_m", alignment.median_residual_m},
                              {"max_residual_m", *std::max_element(alignment.residual_m.begin(), alignment.residual_m.end())},
                              {"rms_horizontal_m", alignment.rms_horizontal_m},
                              {"rms_vertical_m", alignment.rms_vertical_m},
                              {"heights", heights},
                              {"scale_known", true}});
  return georeference;
}

}  // namespace

nlohmann::json reconstructScene(const fs::path& photos_folder, const fs::path& out, const ReconstructOptions& options) {
  const fs::path scene = folderPath(out);
  if (fs::exists(scene)) throw fileError(scene, "exists already: choose another --out (or remove it)");
  PartialFolder work{temporarySibling(scene)};
  fs::create_directories(work.path);
  nlohmann::json report = {{"photos_folder", fs::absolute(photos_folder).lexically_normal().string()}};
  nlohmann::json seconds = nlohmann::json::object();

  auto start = Clock::now();
  const std::vector<SurveyPhoto> photos = importPhotos(photos_folder, work.path / "images", {options.max_size});
  std::size_t with_gps = 0;
  for (const SurveyPhoto& photo : photos) with_gps += photo.metadata.gps.has_value();
  if (with_gps < 3 && !options.origin)
    throw fileError(photos_folder, std::to_string(with_gps) + " of " + std::to_string(photos.size()) +
                                       " photos have a GPS position in their EXIF: give --origin LAT,LON[,H] to place "
                                       "the model (its scale is then unknown)");
  seconds["import"] = secondsSince(start);

  // COLMAP's logs live beside the scene until it is complete, so that a failure leaves them to read.
  const fs::path logs = scene.string() + ".colmap-logs";
  fs::remove_all(logs);
  const ColmapRunner colmap(logs);
  const fs::path database = work.path / "colmap" / "database.db";
  fs::create_directories(database.parent_path());
  start = Clock::now();
  extractFeatures(colmap, database, work.path / "images", photos, options);
  seconds["features"] = secondsSince(start);
  start = Clock::now();
  report["matcher"] = matchFeatures(colmap, database, photos.size(), with_gps, options);
  seconds["matching"] = secondsSince(start);
  start = Clock::now();
  fs::create_directories(work.path / "colmap" / "sparse");
  colmap.run("mapper",
             {{"database_path", database.string()}, {"image_path", (work.path / "images").string()},
              {"output_path", (work.path / "colmap" / "sparse").string()}, {"Mapper.num_threads", threads(options)}},
             "mapping", photos.size(), "photos", "Registering image #\\d+ \\((\\d+)\\)");
  seconds["mapping"] = secondsSince(start);

  const MapperModel mapped = largestModel(work.path / "colmap" / "sparse");
  const SparseModel& model = mapped.model;
  const std::size_t needed =
      std::max<std::size_t>(static_cast<std::size_t>(std::ceil(options.min_registered_fraction * photos.size())), 2);
  if (model.images.size() < needed)
    throw Error("COLMAP registered only " + std::to_string(model.images.size()) + " of " + std::to_string(photos.size()) +
                " photos (at least " + std::to_string(needed) + " needed): do the photos overlap enough? (logs: " +
                colmap.logFolder().string() + ")");
  fs::create_directories(work.path / "sparse");
  for (const char* file : {"cameras.bin", "images.bin", "points3D.bin"})
    fs::copy_file(mapped.folder / file, work.path / "sparse" / file);
  report["photos"] = photos.size();
  report["models"] = mapped.models;
  report["model"] = modelFigures(model);

  const Georeference georeference = georeferenceModel(model, photos, options);
  const nlohmann::json geo = georeference.toJson();
  writeJsonFile(work.path / "geo.json", geo);
  report["georeference"] = geo["provenance"];
  report["seconds"] = seconds;
  writeJsonFile(work.path / "reconstruction.json", report);
  fs::rename(logs, work.path / "colmap" / "logs");
  fs::rename(work.path, scene);
  work.keep = true;
  return report;
}

}  // namespace aerial_lift
