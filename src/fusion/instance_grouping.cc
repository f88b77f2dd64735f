#include "aerial_lift/fusion/instance_grouping.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <unordered_map>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/core/union_find.h"
#include "aerial_lift/field/field_renderer.h"
#include "aerial_lift/field/label_sources.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/fusion/mask_filter.h"
#include "aerial_lift/fusion/plan_grouping.h"
#include "aerial_lift/fusion/rendered_depth.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace fs = std::filesystem;
namespace {

// A neighbour's masks projected into the view: an id map in the view's frame (2x2 splats so the
// strided projection leaves no holes).
cv::Mat1i projectMasks(const GroupingView& from, const GroupingView& into, int stride) {
  cv::Mat1i projected(into.masks.size(), 0);
  const int width = from.masks.cols;
  for (int r = 0; r < from.masks.rows; r += stride)
    for (int c = 0; c < width; c += stride) {
      const int id = from.masks(r, c);
      if (id == 0 || from.depth.depth(r, c) <= 0) continue;
      Projection p;
      if (!projectVisible(into.depth, backProject(from.depth, r * width + c), p)) continue;
      for (int dr = 0; dr < stride; ++dr)
        for (int dc = 0; dc < stride; ++dc) {
          const int rr = std::min(p.row + dr, projected.rows - 1), cc = std::min(p.column + dc, projected.cols - 1);
          projected(rr, cc) = id;
        }
    }
  return projected;
}

std::uint64_t pairKey(int a, int b) { return (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b)); }

}  // namespace

std::string groupingMethodName(GroupingMethod method) { return method == GroupingMethod::kPlan ? "plan" : "views"; }

GroupingMethod groupingMethodFromName(const std::string& name) {
  if (name == "plan") return GroupingMethod::kPlan;
  if (name == "views") return GroupingMethod::kViews;
  throw Error("unknown grouping method \"" + name + "\" (use plan or views)");
}

cv::Mat1i groupView(const GroupingView& view, const std::vector<const GroupingView*>& neighbours,
                    const GroupingOptions& options) {
  // Layer 0: the view's own masks; layers 1..: the neighbours' masks projected into it.
  std::vector<cv::Mat1i> layers{view.masks};
  for (const GroupingView* n : neighbours) layers.push_back(projectMasks(*n, view, options.stride));
  // Nodes: (layer, mask id) numbered densely.
  std::unordered_map<std::uint64_t, int> node_of;
  std::vector<std::int64_t> area;
  auto node = [&](int layer, int id) {
    const auto [it, inserted] = node_of.try_emplace((std::uint64_t(layer) << 32) | std::uint32_t(id), int(area.size()));
    if (inserted) area.push_back(0);
    return it->second;
  };
  std::unordered_map<std::uint64_t, std::int64_t> intersection;
  std::vector<int> here;
  const int pixels = static_cast<int>(view.masks.total());
  std::vector<std::vector<int>> pixel_nodes(pixels);
  for (int p = 0; p < pixels; ++p) {
    here.clear();
    for (std::size_t l = 0; l < layers.size(); ++l) {
      const int id = layers[l](p / view.masks.cols, p % view.masks.cols);
      if (id != 0) here.push_back(node(static_cast<int>(l), id));
    }
    for (int a : here) ++area[a];
    for (std::size_t i = 0; i < here.size(); ++i)
      for (std::size_t j = i + 1; j < here.size(); ++j) ++intersection[pairKey(here[i], here[j])];
    pixel_nodes[p] = here;
  }
  // Cross-view masks: nodes of different views whose intersection over the smaller area > tau.
  UnionFind components(area.size());
  for (const auto& [key, count] : intersection) {
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    if (count > options.tau * std::min(area[a], area[b])) components.join(a, b);
  }
  // Guidance map: cross-view masks painted smallest first, so larger ones end on top.
  std::unordered_map<int, std::int64_t> component_area;
  for (int p = 0; p < pixels; ++p) {
    std::vector<int> seen;
    for (int n : pixel_nodes[p]) {
      const int c = components.find(n);
      if (std::find(seen.begin(), seen.end(), c) == seen.end()) seen.push_back(c), ++component_area[c];
    }
  }
  cv::Mat1i guidance(view.masks.size(), -1);
  for (int p = 0; p < pixels; ++p) {
    int best = -1;
    for (int n : pixel_nodes[p]) {
      const int c = components.find(n);
      if (best < 0 || component_area[c] > component_area[best]) best = c;
    }
    guidance(p / view.masks.cols, p % view.masks.cols) = best;
  }
  // Groups: the view's masks with more than half of their pixels on one guidance id.
  std::unordered_map<int, std::unordered_map<int, int>> votes;  // own mask -> guidance -> pixels
  std::unordered_map<int, int> own_area;
  for (int p = 0; p < pixels; ++p) {
    const int id = view.masks(p / view.masks.cols, p % view.masks.cols);
    if (id == 0) continue;
    ++own_area[id];
    ++votes[id][guidance(p / view.masks.cols, p % view.masks.cols)];
  }
  std::unordered_map<int, int> group_of_guidance, group_of_mask;
  int next_group = 1;
  for (const auto& [id, counts] : votes) {
    int best = -1, best_count = 0;
    for (const auto& [g, count] : counts)
      if (count > best_count) best = g, best_count = count;
    if (best >= 0 && 2 * best_count > own_area[id]) {
      const auto [it, inserted] = group_of_guidance.try_emplace(best, next_group);
      if (inserted) ++next_group;
      group_of_mask[id] = it->second;
    } else {
      group_of_mask[id] = next_group++;
    }
  }
  cv::Mat1i groups(view.masks.size(), 0);
  for (int p = 0; p < pixels; ++p) {
    const int id = view.masks(p / view.masks.cols, p % view.masks.cols);
    if (id != 0) groups(p / view.masks.cols, p % view.masks.cols) = group_of_mask[id];
  }
  return groups;
}

void groupInstanceLabels(const Scene& scene, Run& run, const GroupingOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const TrainedFields fields = TrainedFields::load(run);
  const FieldRenderer renderer(fields);
  const SemanticSource semantic = semanticSource(scene, run, options.semantic_labels);
  CameraRayCache rays;
  const auto& scene_views = scene.views();
  std::vector<GroupingView> views(scene_views.size());
  int dropped = 0;
  {
    Progress progress("group: depth and masks", scene_views.size(), "views");
    for (std::size_t v = 0; v < scene_views.size(); ++v) {
      const View& view = scene_views[v];
      views[v].depth = {&view, &rays.get(*view.camera), renderedDepth(run, view, renderer)};
      SamMaskSet masks = scene.loadSamMasks(view);
      if (options.filter) {
        MaskFilterResult filtered = filterNestedMasks(masks, views[v].depth, options.min_height);
        dropped += filtered.dropped;
        masks = std::move(filtered.masks);
      }
      masks.toIdMap().convertTo(views[v].masks, CV_32S);
      views[v].masks.setTo(0, semantic(view) != scene.classes().building());
      progress.advance();
    }
  }
  std::vector<DepthView> depth_views;
  for (const auto& v : views) depth_views.push_back(v.depth);
  bool in_plan = options.cross_view && options.method == GroupingMethod::kPlan;
  PlanGroupingResult plan;
  if (in_plan) {
    plan = groupInPlan(views, options.plan);
    Progress::message("group", std::to_string(plan.group_count) + " buildings in the ground plan (cells of " +
                                   std::to_string(plan.cell_m) + " m)");
    if (plan.group_count == 0) {
      // Nothing the photos agree on (a field trained too briefly renders no usable depth): the
      // masks are grouped per view rather than not at all.
      Progress::message("group", "no building in the ground plan: grouping per view instead");
      in_plan = false;
    }
  }
  const auto neighbours = in_plan ? std::vector<std::vector<std::size_t>>(views.size())
                                  : overlappingViews(depth_views, options.max_neighbours);
  std::vector<double> seconds(views.size(), 0.0);
  writeDirectoryAtomically(run.labelsFolder(options.output), [&](const fs::path& folder) {
    Progress progress("group", views.size(), "views");
    tbb::parallel_for(std::size_t(0), views.size(), [&](std::size_t v) {
      const auto view_start = std::chrono::steady_clock::now();
      cv::Mat1i groups = views[v].masks;
      if (in_plan) {
        groups = plan.groups[v];
      } else if (options.cross_view) {
        std::vector<const GroupingView*> near;
        for (std::size_t u : neighbours[v]) near.push_back(&views[u]);
        groups = groupView(views[v], near, options);
      }
      cv::Mat1w ids;
      groups.convertTo(ids, CV_16U);
      const fs::path file = folder / (scene_views[v].stem + ".png");
      fs::create_directories(file.parent_path());
      writeImage(file, ids);
      seconds[v] = std::chrono::duration<double>(std::chrono::steady_clock::now() - view_start).count();
      progress.advance();
    });
  });
  double total = 0, longest = 0;
  for (double s : seconds) total += s, longest = std::max(longest, s);
  Progress::message("group", std::to_string(dropped) + " nested masks dropped by the geometry filter; " +
                                 "grouping took " + std::to_string(total / std::max<std::size_t>(1, views.size())) +
                                 " s per view on average (" + std::to_string(longest) + " s at most)");
  nlohmann::json& record = run.stage("group:" + options.output);
  record = {{"status", "done"},
            {"method", groupingMethodName(in_plan || !options.cross_view ? options.method : GroupingMethod::kViews)},
            {"consistent_ids", in_plan},
            {"tau", options.tau},
            {"min_height", options.min_height},
            {"filter", options.filter},
            {"cross_view", options.cross_view},
            {"semantic_labels", options.semantic_labels},
            {"nested_masks_dropped", dropped},
            {"seconds_per_view", total / std::max<std::size_t>(1, views.size())},
            {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}};
  if (in_plan)
    record["plan"] = {{"cell_m", plan.cell_m},
                      {"core_share", options.plan.core_share},
                      {"min_share", options.plan.min_share},
                      {"min_votes", options.plan.min_votes},
                      {"min_area_m2", options.plan.min_area_m2},
                      {"groups", plan.group_count}};
  run.save();
}

}  // namespace aerial_lift
