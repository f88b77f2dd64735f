#include "aerial_lift/densify/field_dense_cloud.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <chrono>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/core/quantile.h"
#include "aerial_lift/field/field_renderer.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/trained_fields.h"
#include "aerial_lift/fusion/rendered_depth.h"
#include "aerial_lift/pointcloud/ply_writer.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace {

constexpr std::size_t kMinSfmTrack = 3;

// Distances from the SfM points seen from kMinSfmTrack photos or more to the nearest cloud point.
std::vector<double> sfmDistances(const Scene& scene, const PointChunk& cloud) {
  if (cloud.empty()) return {};
  const Eigen::Vector3d origin = cloud.positions.front();
  auto points = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const Eigen::Vector3d& p : cloud.positions) {
    const Eigen::Vector3f local = (p - origin).cast<float>();
    points->push_back(pcl::PointXYZ(local.x(), local.y(), local.z()));
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(points);
  std::vector<int> index(1);
  std::vector<float> squared(1);
  std::vector<double> distances;
  for (const auto& [id, point] : scene.model().points) {
    if (point.track.size() < kMinSfmTrack) continue;
    const Eigen::Vector3f local = (scene.georeference().modelToEnu(point.xyz) - origin).cast<float>();
    if (tree.nearestKSearch(pcl::PointXYZ(local.x(), local.y(), local.z()), 1, index, squared) == 1)
      distances.push_back(std::sqrt(squared[0]));
  }
  return distances;
}

}  // namespace

std::filesystem::path fieldDenseCloudPath(const Run& run) { return run.folder() / "points" / "field_dense.ply"; }

nlohmann::json densifyRun(const Scene& scene, Run& run, const FieldCloudOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const TrainedFields fields = TrainedFields::load(run);
  const FieldRenderer renderer(fields);
  CameraRayCache rays;
  std::vector<DepthView> views;
  std::vector<cv::Mat3b> photos;
  Progress progress("render depth", scene.trainViews().size(), "views");
  for (const View* view : scene.trainViews()) {
    views.push_back({view, &rays.get(*view->camera), renderedDepth(run, *view, renderer)});
    photos.push_back(scene.loadImage(*view));
    progress.advance();
  }
  progress.finish();
  DepthFusionStatistics statistics;
  PointChunk cloud = fuseDepthMaps(views, photos, options.fusion, &statistics);
  if (cloud.empty())
    throw Error("densify: no surface point of the field is seen by " + std::to_string(options.fusion.min_consistent) +
                " other views (of " + std::to_string(statistics.back_projected) + " back-projected): is the geometry (" +
                run.checkpointPath("geometry").string() + ") trained?");
  const std::vector<double> distances = sfmDistances(scene, cloud);

  // Written in the model frame, as COLMAP's fused.ply, so that it reads like any scene cloud.
  PointChunk model = cloud;
  for (Eigen::Vector3d& p : model.positions) p = scene.georeference().enuToModel(p);
  const Eigen::Matrix3f to_model = scene.georeference().modelToEnuTransform().rotation.transpose().cast<float>();
  for (Eigen::Vector3f& n : model.normals) n = to_model * n;
  const double scale = scene.metresPerModelUnit();
  std::filesystem::create_directories(fieldDenseCloudPath(run).parent_path());
  PlyLayout layout;
  layout.double_positions = layout.normals = layout.colors = true;
  PlyPointWriter writer(fieldDenseCloudPath(run), layout, model.size(),
                        {"aerial_lift dense cloud of the radiance field, model frame (" + std::to_string(scale) +
                         " m per unit)"});
  writer.write(model);
  writer.commit();

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json record = {{"status", "done"},
                           {"views", views.size()},
                           {"back_projected", statistics.back_projected},
                           {"consistent", statistics.consistent},
                           {"points", statistics.kept},
                           {"voxel_m", options.fusion.voxel_m},
                           {"sfm_points_checked", distances.size()},
                           {"sfm_distance_median_m", quantile(distances, 0.5)},
                           {"sfm_distance_p90_m", quantile(distances, 0.9)},
                           {"file", fieldDenseCloudPath(run).string()},
                           {"seconds", seconds}};
  run.stage("densify") = record;
  run.save();
  char summary[256];
  std::snprintf(summary, sizeof summary, "%zu points (of %zu consistent) from %zu views; SfM points to the cloud: median %.3f m, p90 %.3f m",
                statistics.kept, statistics.consistent, views.size(), quantile(distances, 0.5), quantile(distances, 0.9));
  Progress::message("densify", summary);
  return record;
}

}  // namespace aerial_lift
