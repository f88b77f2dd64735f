#pragma once
// Building ids from official footprints (3DBAG's way): each building-class point takes the id of
// the footprint whose outline holds it in plan, so that a building is exactly the official one.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "aerial_lift/geometry/polygon.h"
#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

struct FootprintAssignment {
  std::vector<std::size_t> points_per_footprint;  // building points each footprint received
  std::size_t outside = 0;                         // building points inside no footprint (id 0)
};

// `points` must carry classes; building_ids are replaced: footprint k (0-based) gives id k + 1 to
// the building points inside it (the first footprint in the list where outlines overlap), every
// other point gets 0. Outlines are looked up through a uniform grid of their bounding boxes.
FootprintAssignment assignFootprintIds(PointChunk& points, int building_class,
                                       const std::vector<MultiPolygon>& footprints);

}  // namespace aerial_lift
