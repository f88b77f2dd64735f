#include "aerial_lift/eval/seam_splits.h"

#include <nlohmann/json.hpp>

namespace aerial_lift {

void SeamSplitCounter::add(double x, double y, std::uint32_t true_id, std::uint32_t predicted_id) {
  Counts& counts = buildings_[true_id];
  ++counts.per_core[plan_.coreBlockAt(x, y)];
  if (predicted_id != 0) ++counts.per_id[predicted_id];
}

nlohmann::json SeamSplitCounter::figures() const {
  int across = 0, across_split = 0, elsewhere = 0, elsewhere_split = 0;
  std::vector<std::uint32_t> split_ids;
  for (const auto& [id, counts] : buildings_) {
    int cores = 0;
    for (const auto& [core, n] : counts.per_core) cores += core >= 0 && n >= min_points_per_core_;
    std::size_t with_id = 0;
    for (const auto& entry : counts.per_id) with_id += entry.second;
    int large_ids = 0;
    for (const auto& entry : counts.per_id) large_ids += double(entry.second) >= min_share_ * double(with_id);
    const bool split = large_ids >= 2;
    if (cores >= 2) {
      ++across;
      across_split += split;
      if (split) split_ids.push_back(id);
    } else {
      ++elsewhere;
      elsewhere_split += split;
    }
  }
  return {{"true_buildings_across_seams", across},
          {"split_across_seams", across_split},
          {"true_buildings_elsewhere", elsewhere},
          {"split_elsewhere", elsewhere_split},
          {"split_building_ids", split_ids}};
}

}  // namespace aerial_lift
