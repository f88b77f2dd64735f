#pragma once
// Instance grouping in the ground plan: building instances that hold when SAM cuts a roof
// differently in every view (into pieces, with parts missing) and now and then puts two buildings
// in one mask. Every masked building pixel of every view is lifted to 3-D through
// the rendered depth and falls into a cell of a ground-plan grid. For each pair of neighbouring
// cells, every view that sees both inside masks votes: the same mask (together) or two (apart).
// A random cut separates two neighbouring cells of one roof in few views, while the border of two
// buildings is crossed by a mask only in the views where SAM merged them. Cells nearly always
// together form cores; cores whose shared border is together in more than `min_share` of its
// votes are one building. The buildings' ids are the same in every view, so the instance field
// can compare them across a whole batch. A ridge that SAM cuts in most views stays a cut.

#include <vector>

#include <opencv2/core.hpp>

namespace aerial_lift {

struct GroupingView;

struct PlanGroupingOptions {
  double cell_m = 0.0;       // cell side; 0: twice the median ground size of a pixel, at least 0.5 m
  double core_share = 0.8;   // together votes / all votes above which two neighbouring cells are one core
  double min_share = 0.5;    // the same over a shared border, above which two cores are one building
  int min_votes = 2;         // fewer votes leave two cells apart
  double min_area_m2 = 50.0; // groups of a smaller ground area are dropped (no label)
};

struct PlanGroupingResult {
  std::vector<cv::Mat1i> groups;  // per view: group ids (0 = none), the same id in every view
  int group_count = 0;
  double cell_m = 0.0;
};

// `views[v].masks` hold the view's (filtered) SAM mask ids on building pixels only.
PlanGroupingResult groupInPlan(const std::vector<GroupingView>& views, const PlanGroupingOptions& options);

}  // namespace aerial_lift
