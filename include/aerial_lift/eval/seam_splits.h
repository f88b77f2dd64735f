#pragma once
// Whether a survey's seams cut buildings apart (blocks/block_plan.h): the true buildings whose
// points lie in two or more block cores, and how many of them carry more than one building id in a
// run's labelled cloud. The same count over the buildings that no seam crosses tells the seams'
// share from the fields' own splits. A building is split when two or more ids each hold at least
// `min_share` of its points that have an id.

#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "aerial_lift/blocks/block_plan.h"

namespace aerial_lift {

class SeamSplitCounter {
 public:
  explicit SeamSplitCounter(const BlockPlan& plan, double min_share = 0.1, std::size_t min_points_per_core = 20)
      : plan_(plan), min_share_(min_share), min_points_per_core_(min_points_per_core) {}
  // A point of true building `true_id` (> 0) at ground-plan (x, y), labelled `predicted_id` (0 = none).
  void add(double x, double y, std::uint32_t true_id, std::uint32_t predicted_id);
  // {"true_buildings_across_seams", "split_across_seams", "true_buildings_elsewhere",
  //  "split_elsewhere", "split_building_ids"}.
  nlohmann::json figures() const;

 private:
  struct Counts {
    std::map<int, std::size_t> per_core;
    std::map<std::uint32_t, std::size_t> per_id;
  };
  const BlockPlan& plan_;
  double min_share_;
  std::size_t min_points_per_core_;
  std::map<std::uint32_t, Counts> buildings_;
};

}  // namespace aerial_lift
