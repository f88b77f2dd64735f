#pragma once
// Query of the trained fields at the dense MVS points: every point gets the semantic field's class
// and confidence (max softmax) and, when it is a building point, a building id from the instance
// field (embedding -> nearest cluster centroid, or the assignment slot). Points that no training
// camera sees, or that lie in empty space (outside the occupied cells of the radiance field's
// occupancy grid: MVS outliers, far from the reconstructed surface), are left unlabelled.

#include <cstdint>
#include <vector>

#include "aerial_lift/core/progress.h"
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

// The query as a filter stage of the point pipeline (PDAL's filter): every chunk read through it
// comes from `source` (ENU points) labelled by `fields` (semantic and instance stages done), with
// the positions, normals and colours the source had, classes, building ids and confidences. Chunks
// are at most 65536 points (the batch the fields are evaluated in), so memory does not grow with
// the cloud. Progress "query" on stderr until the source is exhausted.
class PointQuery : public PointSource {
 public:
  PointQuery(const TrainedFields& fields, std::vector<const View*> cameras, PointSource& source);
  std::uint64_t count() const override { return source_.count(); }
  bool hasNormals() const override { return source_.hasNormals(); }
  bool hasColors() const override { return source_.hasColors(); }
  bool read(std::size_t max_points, PointChunk& chunk) override;
  // Of the points read so far; `seconds` the time spent reading and labelling them.
  const QueryStatistics& statistics() const { return statistics_; }

 private:
  void label(PointChunk& chunk);

  const TrainedFields& fields_;
  std::vector<const View*> cameras_;
  PointSource& source_;
  QueryStatistics statistics_;
  Progress progress_;
};

}  // namespace aerial_lift
