#pragma once
// The building points of a streamed cloud, held apart with their places in the stream. Building
// ids are decided over all building points together (the clean-up's connected pieces, the
// footprints' outlines), but nothing else about a point needs its neighbours: the subset lets the
// ids be decided without holding the rest of the cloud, then put back as the cloud streams again.

#include <cstdint>
#include <vector>

#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

class BuildingPointSubset {
 public:
  explicit BuildingPointSubset(int building_class) : building_class_(building_class) {}
  // Keeps the building-class points of `chunk` (which carries labels), whose first point is point
  // `first` of the stream; chunks come in stream order.
  void collect(const PointChunk& chunk, std::uint64_t first);
  // The kept points (positions, classes, building ids), in stream order, to decide the ids on.
  PointChunk& points() { return points_; }
  // Sets the building ids of `chunk` (whose first point is point `first` of the stream): a kept
  // point's id from points(), 0 for every other point.
  void applyTo(PointChunk& chunk, std::uint64_t first) const;

 private:
  int building_class_;
  PointChunk points_;
  std::vector<std::uint64_t> indices_;  // stream place of each kept point, ascending
};

}  // namespace aerial_lift
