#pragma once
// Makes the building ids of labelled points spatially coherent, as a GIS user expects: each id's
// points are split into connected pieces (PCL Euclidean clustering); the largest piece keeps the
// id, other large pieces become buildings of their own (an id is never two far-apart places), and
// small fragments (and building points left without an id) join the building they touch or, when
// they touch none, lose their id. Buildings too small to be one are treated as fragments. Last,
// ids are split where their roofs step and, if asked, joined where they run on into each other
// (continuous_roofs.h).

#include <cstddef>
#include <cstdint>

#include "aerial_lift/analytics/continuous_roofs.h"
#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

struct BuildingCleanupOptions {
  double cluster_tolerance = 1.5;         // metres between points of one piece
  std::size_t min_building_points = 150;  // smaller pieces are fragments
  double attach_radius = 3.0;             // metres within which a fragment joins a building
  bool split_roof_steps = true;
  bool join_continuous_roofs = false;
  ContinuousRoofOptions roofs;
};

struct BuildingCleanupStatistics {
  int pieces_split_off = 0;    // became buildings of their own
  int fragments_attached = 0;  // joined a neighbouring building
  int fragments_dropped = 0;   // touched no building: id 0
  int roofs_joined = 0;        // ids joined into a neighbour whose roof theirs runs on into
  int roofs_split = 0;         // new ids of roof pieces that stepped against the rest of their id
  int buildings = 0;           // distinct ids after the clean-up
};

// `points` must carry classes and building_ids; ids are renumbered 1..n at the end.
BuildingCleanupStatistics cleanBuildingIds(PointChunk& points, int building_class, const BuildingCleanupOptions& options);

// Building ids from the building class alone, for a classified cloud that comes without them
// (airborne LiDAR, a contractor's cloud): all building points start as one building, which
// cleanBuildingIds() splits into its connected pieces. The pieces are connected in 3-D, so roofs
// that step in height by more than the cluster tolerance, or stand apart by more than it, become
// buildings of their own; roofs that join at one height stay one building.
BuildingCleanupStatistics buildingIdsFromClass(PointChunk& points, int building_class,
                                               const BuildingCleanupOptions& options);
// The clean-up buildingIdsFromClass() is meant for: pieces 1 m apart in 3-D, fragments under 150
// points attached within 3 m, no roof-step splits or joins (the pieces already part at steps).
BuildingCleanupOptions classOnlyCleanupOptions();

}  // namespace aerial_lift
