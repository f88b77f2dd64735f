#include "aerial_lift/lift/building_point_subset.h"

#include <algorithm>

namespace aerial_lift {

void BuildingPointSubset::collect(const PointChunk& chunk, std::uint64_t first) {
  for (std::size_t i = 0; i < chunk.size(); ++i) {
    if (chunk.classes[i] != building_class_) continue;
    points_.positions.push_back(chunk.positions[i]);
    points_.classes.push_back(chunk.classes[i]);
    points_.building_ids.push_back(chunk.building_ids[i]);
    indices_.push_back(first + i);
  }
}

void BuildingPointSubset::applyTo(PointChunk& chunk, std::uint64_t first) const {
  chunk.building_ids.assign(chunk.size(), 0);
  for (auto k = static_cast<std::size_t>(std::lower_bound(indices_.begin(), indices_.end(), first) - indices_.begin());
       k < indices_.size() && indices_[k] < first + chunk.size(); ++k)
    chunk.building_ids[indices_[k] - first] = points_.building_ids[k];
}

}  // namespace aerial_lift
