#pragma once
// A dense point cloud from per-view depth maps, as COLMAP's stereo_fusion makes one from MVS depth:
// every pixel with depth back-projected, kept only where enough other views see the same surface
// there (projectVisible of view_projection.h), coloured from its photo, with a normal from its depth
// map's neighbours (towards the camera), and thinned to one point per voxel (PCL VoxelGrid, tile by
// tile so that its voxel indices never overflow on a city).

#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

#include "aerial_lift/fusion/view_projection.h"
#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

struct DepthFusionOptions {
  std::size_t neighbours = 8;          // views each point is checked against (nearest camera centres)
  std::size_t min_consistent = 2;      // of them, how many must see the point on their own surface
  double relative_tolerance = 0.01;    // a point and a neighbour's depth agree within the larger of
  double absolute_tolerance_m = 0.3;   // relative_tolerance * depth and this
  double voxel_m = 0.15;               // thinning
};

struct DepthFusionStatistics {
  std::size_t back_projected = 0, consistent = 0, kept = 0;
};

// `colours[k]` is the photo of `views[k]` (same size as its depth). ENU positions, normals and colours.
PointChunk fuseDepthMaps(const std::vector<DepthView>& views, const std::vector<cv::Mat3b>& colours,
                         const DepthFusionOptions& options = {}, DepthFusionStatistics* statistics = nullptr);

}  // namespace aerial_lift
