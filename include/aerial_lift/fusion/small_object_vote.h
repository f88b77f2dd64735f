#pragma once
// A cross-view vote on cars and trees, through SAM masks. A segmenter misses a car in some views
// and grows or shrinks a tree crown in others, each view on its own, and the far-view fusion
// decides only building versus ground. Here each SAM mask of a view asks its overlapping training
// views what they label its pixels' 3-D points (through the rendered depth, with the occlusion
// test): a mask of a car's (tree's) size whose votes are car (tree) often enough becomes that class
// whole, and a car or tree pixel outside such masks loses its class where the views that see it
// rarely give it (a view's own label is what is put to the vote, so it has none). Not in the paper (its refinement only replaces a class mask that a SAM mask
// overlaps); written here.

#include <opencv2/core.hpp>
#include <vector>

#include "aerial_lift/fusion/view_projection.h"
#include "aerial_lift/scene/class_table.h"
#include "aerial_lift/scene/sam_masks.h"

namespace aerial_lift {

struct SmallObjectVoteOptions {
  bool enabled = true;
  // Of a mask's (a pixel's) votes, the share that must be car (tree). A car is missed in many
  // views and is a few pixels wide, so fewer of its votes say car than a tree's say tree; chosen
  // on the label IoU of seeds 1-3 of `small` (README, Synthetic city).
  double car_share = 0.15;
  double tree_share = 0.4;
  double max_car_area_m2 = 40.0;    // a larger mask (a car park, a roof) never becomes a car
  double max_tree_area_m2 = 400.0;  // nor a tree
  int stride = 2;                   // pixel step of a mask's votes
  int max_voters = 12;              // overlapping training views asked per view
};

// A view that votes: its rendered depth (for the occlusion test) and its labels.
struct VotingView {
  DepthView depth;
  const cv::Mat1b* labels = nullptr;
};

// `labels` of `view` after the vote of `voters` (its overlapping views, not the view itself).
cv::Mat1b voteSmallObjects(const cv::Mat1b& labels, const SamMaskSet& masks, const DepthView& view,
                           const std::vector<VotingView>& voters, const ClassTable& classes,
                           const SmallObjectVoteOptions& options);

}  // namespace aerial_lift
