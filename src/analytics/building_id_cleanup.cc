#include "aerial_lift/analytics/building_id_cleanup.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <map>
#include <unordered_map>

namespace aerial_lift {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr cloudOf(const PointChunk& points, const std::vector<std::uint32_t>& indices) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(indices.size());
  for (std::uint32_t i : indices) {
    const Eigen::Vector3d& p = points.positions[i];
    cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  }
  return cloud;
}

}  // namespace

BuildingCleanupStatistics cleanBuildingIds(PointChunk& points, int building_class, const BuildingCleanupOptions& options) {
  BuildingCleanupStatistics stats;
  std::map<std::uint32_t, std::vector<std::uint32_t>> by_id;
  std::vector<std::uint32_t> loose;  // building points without an id
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    if (points.classes[i] != building_class) {
      points.building_ids[i] = 0;
      continue;
    }
    if (points.building_ids[i] == 0)
      loose.push_back(i);
    else
      by_id[points.building_ids[i]].push_back(i);
  }
  // Split every id into connected pieces; keep the largest, promote large others, collect fragments.
  std::uint32_t next_id = by_id.empty() ? 1 : by_id.rbegin()->first + 1;
  std::vector<std::vector<std::uint32_t>> fragments;
  for (auto& [id, members] : by_id) {
    std::vector<pcl::PointIndices> pieces;
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
    auto cloud = cloudOf(points, members);
    auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
    tree->setInputCloud(cloud);
    extraction.setClusterTolerance(options.cluster_tolerance);
    extraction.setMinClusterSize(1);
    extraction.setMaxClusterSize(static_cast<int>(members.size()));
    extraction.setSearchMethod(tree);
    extraction.setInputCloud(cloud);
    extraction.extract(pieces);  // largest first
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      std::vector<std::uint32_t> piece;
      for (int local : pieces[k].indices) piece.push_back(members[local]);
      if (k == 0 && piece.size() >= options.min_building_points) continue;  // keeps the id
      if (piece.size() >= options.min_building_points) {
        for (std::uint32_t i : piece) points.building_ids[i] = next_id;
        ++next_id;
        ++stats.pieces_split_off;
      } else {
        for (std::uint32_t i : piece) points.building_ids[i] = 0;
        fragments.push_back(std::move(piece));
      }
    }
  }
  for (std::uint32_t i : loose) fragments.push_back({i});
  // Fragments join the building most of their neighbours within the radius belong to.
  std::vector<std::uint32_t> anchored;
  for (std::uint32_t i = 0; i < points.size(); ++i)
    if (points.building_ids[i] != 0) anchored.push_back(i);
  if (!anchored.empty()) {
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(cloudOf(points, anchored));
    std::vector<int> found;
    std::vector<float> distances;
    std::vector<std::pair<std::vector<std::uint32_t>*, std::uint32_t>> decisions;
    for (auto& fragment : fragments) {
      std::unordered_map<std::uint32_t, int> votes;
      for (std::uint32_t i : fragment) {
        const Eigen::Vector3d& p = points.positions[i];
        if (tree.radiusSearch(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())),
                              options.attach_radius, found, distances, 16) > 0)
          for (int k : found) ++votes[points.building_ids[anchored[k]]];
      }
      std::uint32_t best = 0;
      int best_votes = 0;
      for (const auto& [id, count] : votes)
        if (count > best_votes) best = id, best_votes = count;
      decisions.emplace_back(&fragment, best);
    }
    for (auto& [fragment, id] : decisions) {
      for (std::uint32_t i : *fragment) points.building_ids[i] = id;
      (id ? stats.fragments_attached : stats.fragments_dropped)++;
    }
  } else {
    stats.fragments_dropped = static_cast<int>(fragments.size());
  }
  if (options.split_roof_steps) stats.roofs_split = splitRoofsAtSteps(points, options.roofs);
  if (options.join_continuous_roofs) stats.roofs_joined = joinContinuousRoofs(points, options.roofs);
  // Dense ids 1..n.
  std::unordered_map<std::uint32_t, std::uint32_t> renumber;
  for (std::uint32_t& id : points.building_ids)
    if (id != 0) id = renumber.try_emplace(id, static_cast<std::uint32_t>(renumber.size() + 1)).first->second;
  stats.buildings = static_cast<int>(renumber.size());
  return stats;
}

BuildingCleanupStatistics buildingIdsFromClass(PointChunk& points, int building_class,
                                               const BuildingCleanupOptions& options) {
  points.building_ids.assign(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points.classes[i] == building_class) points.building_ids[i] = 1;
  return cleanBuildingIds(points, building_class, options);
}

BuildingCleanupOptions classOnlyCleanupOptions() {
  BuildingCleanupOptions options;
  options.cluster_tolerance = 1.0;
  options.min_building_points = 150;
  options.attach_radius = 3.0;
  options.split_roof_steps = false;
  options.join_continuous_roofs = false;
  return options;
}

}  // namespace aerial_lift
