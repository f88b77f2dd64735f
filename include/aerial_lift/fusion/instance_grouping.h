#pragma once
// Cross-view instance label grouping (Aerial Lifting, Algorithm 1). SAM splits a large building
// differently in every view; other views, where the building is split elsewhere or not at all,
// tell which pieces belong together. For a view: the (filtered) SAM masks of its overlapping
// views are projected into it through the rendered depth with an occlusion test; masks of
// different views whose intersection over the smaller area exceeds tau are merged into cross-view
// masks; these are layered smallest first into a guidance map; the view's masks that have more
// than half of their pixels on one guidance id form one group. Group ids are local to the view.

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "aerial_lift/fusion/plan_grouping.h"
#include "aerial_lift/fusion/view_projection.h"
#include "aerial_lift/scene/sam_masks.h"

namespace aerial_lift {

class Scene;
class Run;

// How masks are grouped: per view from its neighbours (Algorithm 1), or once for all views in the
// ground plan (plan_grouping.h), which gives ids that are the same in every view.
enum class GroupingMethod { kViews, kPlan };
std::string groupingMethodName(GroupingMethod method);
GroupingMethod groupingMethodFromName(const std::string& name);

struct GroupingOptions {
  GroupingMethod method = GroupingMethod::kPlan;
  double tau = 0.5;
  double min_height = 10.0;   // metres, geometry-guided filtering
  bool filter = true;         // geometry-guided filtering of nested masks
  bool cross_view = true;     // cross-view grouping
  PlanGroupingOptions plan;   // of the plan method
  int max_neighbours = 12;    // overlapping views used per view
  int stride = 2;             // pixel step when projecting neighbours
  std::string semantic_labels = "fused";  // which labels say "building" (fused, raw or gt)
  std::string output = "groups";          // RUN/labels/<output>
};

// A view's masks (restricted to building pixels) and rendered depth.
struct GroupingView {
  DepthView depth;
  cv::Mat1i masks;  // mask ids, 0 = none
};

// Group ids of `view`'s masks (0 = none) from its neighbours' masks.
cv::Mat1i groupView(const GroupingView& view, const std::vector<const GroupingView*>& neighbours,
                    const GroupingOptions& options);

// The `group` command: RUN/labels/<output>/<stem>.png (16-bit group ids) for every view; the
// stage record "group:<output>" says whether the ids are the same in every view (consistent_ids).
void groupInstanceLabels(const Scene& scene, Run& run, const GroupingOptions& options);

}  // namespace aerial_lift
