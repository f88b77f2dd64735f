#pragma once
// Query of the trained fields at the dense MVS points: every point gets the semantic field's class
// and confidence (max softmax) and, when it is a building point, a building id from the instance
// field (embedding -> nearest cluster centroid, or the assignment slot). Points that no training
// camera sees, or that lie in empty space (outside the occupied cells of the radiance field's
// occupancy grid: MVS outliers, far from the reconstructed surface), are left unlabelled.
// Points stream through in chunks; only the output arrays grow with the cloud.

#include <cstdint>
#include <vector>

#include "aerial_lift/field/trained_fields.h"
#include "aerial_lift/pointcloud/point_source.h"

namespace aerial_lift {

struct View;

struct QueryStatistics {
  std::uint64_t points = 0;
  std::uint64_t unseen = 0;        // in no training view
  std::uint64_t off_surface = 0;   // in empty space
  std::uint64_t labelled = 0;
  double seconds = 0.0;
};

// Labels `source` (ENU points) with `fields` (semantic and instance stages done). The result
// carries positions, normals and colours as the source had them, classes, building ids and
// confidences.
PointChunk queryPoints(const TrainedFields& fields, const std::vector<const View*>& cameras, PointSource& source,
                       QueryStatistics& statistics);

}  // namespace aerial_lift
