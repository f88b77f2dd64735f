#include "aerial_lift/densify/depth_map_fusion.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace {

// PCL's VoxelGrid counts voxels in 32-bit integers: cubes of this many voxels a side keep the count
// of a tile's box below 2^31.
constexpr double kTileVoxels = 1000.0;

struct FusedPoint {
  Eigen::Vector3d position;
  Eigen::Vector3f normal;
  Rgb8 colour;
};

std::vector<std::vector<std::size_t>> nearestViews(const std::vector<DepthView>& views, std::size_t count) {
  std::vector<std::vector<std::size_t>> neighbours(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) {
    std::vector<std::pair<double, std::size_t>> by_distance;
    for (std::size_t j = 0; j < views.size(); ++j)
      if (j != i) by_distance.emplace_back((views[j].view->center - views[i].view->center).squaredNorm(), j);
    std::sort(by_distance.begin(), by_distance.end());
    for (std::size_t k = 0; k < std::min(count, by_distance.size()); ++k) neighbours[i].push_back(by_distance[k].second);
  }
  return neighbours;
}

// One point per voxel of `points`, positions, normals and colours averaged (PCL VoxelGrid), cube by cube.
std::vector<FusedPoint> thinned(const std::vector<FusedPoint>& points, double voxel) {
  if (points.empty()) return {};
  const double tile = kTileVoxels * voxel;
  std::map<std::array<std::int64_t, 3>, std::vector<std::size_t>> tiles;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::array<std::int64_t, 3> key;
    for (int a = 0; a < 3; ++a) key[a] = static_cast<std::int64_t>(std::floor(points[i].position[a] / tile));
    tiles[key].push_back(i);
  }
  std::vector<std::vector<FusedPoint>> per_tile(tiles.size());
  std::vector<const std::vector<std::size_t>*> members;
  for (const auto& [key, indices] : tiles) members.push_back(&indices);
  tbb::parallel_for(std::size_t{0}, members.size(), [&](std::size_t t) {
    const std::vector<std::size_t>& indices = *members[t];
    const Eigen::Vector3d origin = points[indices.front()].position;  // float precision near the tile
    auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZRGBNormal>>();
    cloud->reserve(indices.size());
    for (std::size_t i : indices) {
      const FusedPoint& p = points[i];
      pcl::PointXYZRGBNormal q;
      const Eigen::Vector3f local = (p.position - origin).cast<float>();
      q.x = local.x(), q.y = local.y(), q.z = local.z();
      q.normal_x = p.normal.x(), q.normal_y = p.normal.y(), q.normal_z = p.normal.z();
      q.r = p.colour[0], q.g = p.colour[1], q.b = p.colour[2];
      cloud->push_back(q);
    }
    pcl::VoxelGrid<pcl::PointXYZRGBNormal> grid;
    grid.setInputCloud(cloud);
    grid.setLeafSize(static_cast<float>(voxel), static_cast<float>(voxel), static_cast<float>(voxel));
    grid.setDownsampleAllData(true);
    pcl::PointCloud<pcl::PointXYZRGBNormal> out;
    grid.filter(out);
    for (const auto& q : out) {
      Eigen::Vector3f normal(q.normal_x, q.normal_y, q.normal_z);
      normal = normal.norm() > 1e-6f ? normal.normalized() : Eigen::Vector3f::UnitZ();
      per_tile[t].push_back({origin + Eigen::Vector3d(q.x, q.y, q.z), normal, Rgb8{q.r, q.g, q.b}});
    }
  });
  std::vector<FusedPoint> result;
  for (auto& tile_points : per_tile) result.insert(result.end(), tile_points.begin(), tile_points.end());
  return result;
}

}  // namespace

PointChunk fuseDepthMaps(const std::vector<DepthView>& views, const std::vector<cv::Mat3b>& colours,
                         const DepthFusionOptions& options, DepthFusionStatistics* statistics) {
  for (std::size_t k = 0; k < views.size(); ++k)
    if (colours.size() != views.size() || colours[k].size() != views[k].depth.size())
      throw Error("depth fusion: view " + views[k].view->name + ": its photo and depth map differ in size");
  const auto neighbours = nearestViews(views, options.neighbours);
  std::vector<std::vector<FusedPoint>> per_view(views.size());
  std::vector<std::size_t> back_projected(views.size(), 0);
  Progress progress("fuse depth maps", views.size(), "views");
  tbb::parallel_for(std::size_t{0}, views.size(), [&](std::size_t i) {
    const DepthView& own = views[i];
    const int width = own.depth.cols, height = own.depth.rows;
    const auto has = [&](int r, int c) { return r < height && c < width && own.depth(r, c) > 0; };
    Projection projection;
    for (int r = 0; r < height; ++r)
      for (int c = 0; c < width; ++c) {
        if (!has(r, c)) continue;
        ++back_projected[i];
        const Eigen::Vector3d point = backProject(own, r * width + c);
        std::size_t agree = 0;
        for (std::size_t j : neighbours[i])
          agree += projectVisible(views[j], point, projection, options.absolute_tolerance_m, options.relative_tolerance);
        if (agree < options.min_consistent) continue;
        const Eigen::Vector3d towards_camera = (own.view->center - point).normalized();
        Eigen::Vector3d normal = towards_camera;
        if (has(r, c + 1) && has(r + 1, c)) {
          const Eigen::Vector3d n =
              (backProject(own, r * width + c + 1) - point).cross(backProject(own, (r + 1) * width + c) - point);
          if (n.norm() > 1e-12) normal = n.dot(towards_camera) >= 0 ? n.normalized() : Eigen::Vector3d(-n.normalized());
        }
        const cv::Vec3b& colour = colours[i](r, c);
        per_view[i].push_back({point, normal.cast<float>(), Rgb8{colour[0], colour[1], colour[2]}});
      }
    progress.advance();
  });
  progress.finish();
  std::vector<FusedPoint> consistent;
  for (auto& v : per_view) consistent.insert(consistent.end(), v.begin(), v.end());
  const std::vector<FusedPoint> kept = thinned(consistent, options.voxel_m);
  if (statistics) {
    statistics->back_projected = 0;
    for (std::size_t n : back_projected) statistics->back_projected += n;
    statistics->consistent = consistent.size();
    statistics->kept = kept.size();
  }
  PointChunk chunk;
  chunk.resize(kept.size(), true, true, false);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    chunk.positions[k] = kept[k].position;
    chunk.normals[k] = kept[k].normal;
    chunk.colors[k] = kept[k].colour;
  }
  return chunk;
}

}  // namespace aerial_lift
