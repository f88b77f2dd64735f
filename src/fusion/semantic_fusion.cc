#include "aerial_lift/fusion/semantic_fusion.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <deque>
#include <opencv2/imgproc.hpp>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/field_renderer.h"
#include "aerial_lift/field/label_sources.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/fusion/rendered_depth.h"
#include "aerial_lift/fusion/segmenter_runner.h"
#include "aerial_lift/fusion/small_object_vote.h"
#include "aerial_lift/scene/camera_set.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace fs = std::filesystem;

Camera pinholeOf(const Camera& camera, std::uint32_t id) {
  return Camera::pinhole(id, camera.width, camera.height, camera.fx(), camera.fy(), camera.cx(), camera.cy());
}

View farView(const View& view, double offset, const Camera& pinhole) {
  View far = view;
  far.camera = &pinhole;
  const Eigen::Vector3d optical_axis = view.rotation.transpose() * Eigen::Vector3d::UnitZ();
  far.center = view.center - offset * optical_axis;
  return far;
}

cv::Mat1b fuseWithFarLabels(const cv::Mat1b& labels, const DepthView& view, const cv::Mat1b& far_labels,
                            const DepthView& far_view, const ClassTable& classes) {
  cv::Mat1b fused = labels.clone();
  const int building = classes.building(), ground = classes.ground();
  auto decides = [&](int c) { return c == building || c == ground; };
  for (int p = 0; p < static_cast<int>(labels.total()); ++p) {
    const int r = p / labels.cols, c = p % labels.cols;
    if (view.depth(r, c) <= 0 || !(decides(labels(r, c)) || labels(r, c) == classes.unlabelled())) continue;
    Projection far;
    if (!projectVisible(far_view, backProject(view, p), far)) continue;
    const int far_label = far_labels(far.row, far.column);
    if (decides(far_label)) fused(r, c) = static_cast<uchar>(far_label);
  }
  return fused;
}

void refineWithSamMasks(cv::Mat1b& labels, const SamMaskSet& masks, const ClassTable& classes, double min_iou) {
  for (const int cls : {classes.car(), classes.tree()}) {
    if (cls < 0) continue;
    cv::Mat1i components;
    const int count = cv::connectedComponents(labels == cls, components, 8, CV_32S);
    for (int k = 1; k < count; ++k) {
      const cv::Mat1b component = components == k;
      const int component_area = cv::countNonZero(component);
      const SamMask* best = nullptr;
      double best_iou = 0.0;
      for (const SamMask& mask : masks.masks) {
        const int inter = cv::countNonZero(component(mask.box) & mask.pixels);
        if (inter == 0) continue;
        const double iou = double(inter) / (component_area + mask.area - inter);
        if (iou > best_iou) best_iou = iou, best = &mask;
      }
      if (!best || best_iou <= min_iou) continue;
      // The SAM mask replaces the class mask: pixels it leaves out fall back to ground.
      labels.setTo(classes.ground(), component);
      labels(best->box).setTo(cls, best->pixels);
    }
  }
}

void fuseSemanticLabels(const Scene& scene, Run& run, const FusionOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const TrainedFields fields = TrainedFields::load(run);
  const FieldRenderer renderer(fields);
  const double offset = options.altitude_offset_in_metres ? options.altitude_offset
                                                          : options.altitude_offset * run.box().longestSide();
  const SemanticSource labels_of = semanticSource(scene, run, options.labels);
  const Similarity3& to_enu = scene.georeference().modelToEnuTransform();
  CameraRayCache rays;
  const auto& views = scene.views();
  Progress::message("fuse", "far views " + std::to_string(offset) + " m behind each of " +
                                std::to_string(views.size()) + " views");
  fs::create_directories(renderedDepthFolder(run));
  std::vector<DepthView> depths(views.size());
  std::vector<cv::Mat1b> far_fused(views.size());
  {
    Progress rendering("fuse: render near and far views", 2 * views.size(), "views");
    for (std::size_t begin = 0; begin < views.size(); begin += options.batch_views) {
      const std::size_t end = std::min(views.size(), begin + options.batch_views);
      std::deque<Camera> pinholes;
      std::vector<View> far_views;
      std::vector<DepthView> far;
      std::vector<SegmenterCamera> cameras;
      std::vector<cv::Mat3b> images;
      for (std::size_t v = begin; v < end; ++v) {
        const View& view = views[v];
        depths[v] = {&view, &rays.get(*view.camera), renderer.render(view, RenderContent::kGeometryOnly).depth};
        writeRenderedDepth(run, view, depths[v].depth);
        rendering.advance();
        pinholes.push_back(pinholeOf(*view.camera, 2000000 + static_cast<std::uint32_t>(v)));
        far_views.push_back(farView(view, offset, pinholes.back()));
      }
      for (std::size_t k = 0; k < far_views.size(); ++k) {
        const RenderedView rendered = renderer.render(far_views[k]);
        rendering.advance();
        far.push_back({&far_views[k], &rays.get(pinholes[k]), rendered.depth});
        images.push_back(rendered.rgb);
        SegmenterCamera camera;
        const Camera& c = pinholes[k];
        camera.name = far_views[k].stem + ".png";
        camera.width = c.width, camera.height = c.height;
        camera.fx = c.fx(), camera.fy = c.fy(), camera.cx = c.cx(), camera.cy = c.cy();
        modelPose(far_views[k], to_enu, camera.rotation, camera.translation);
        cameras.push_back(camera);
      }
      const std::vector<cv::Mat1b> far_labels =
          runSegmenter(options.segmenter, cameras, images, scene.classes().count(), run.folder());
      for (std::size_t k = 0; k < far_views.size(); ++k)
        far_fused[begin + k] = fuseWithFarLabels(labels_of(views[begin + k]), depths[begin + k], far_labels[k], far[k],
                                                 scene.classes());
    }
  }
  // Cars and trees: the cross-view vote (training views only), then the paper's SAM refinement.
  std::vector<bool> trains(views.size(), false);
  for (const View* view : scene.trainViews()) trains[view->index] = true;
  const auto overlaps = overlappingViews(depths, static_cast<int>(views.size()));
  writeDirectoryAtomically(run.labelsFolder("fused"), [&](const fs::path& folder) {
    Progress progress("fuse: cars and trees", views.size(), "views");
    tbb::parallel_for(std::size_t(0), views.size(), [&](std::size_t v) {
      const SamMaskSet masks = scene.loadSamMasks(views[v]);
      std::vector<VotingView> voters;
      for (std::size_t u : overlaps[v])
        if (trains[u] && static_cast<int>(voters.size()) < options.vote.max_voters) voters.push_back({depths[u], &far_fused[u]});
      cv::Mat1b fused = options.vote.enabled
                            ? voteSmallObjects(far_fused[v], masks, depths[v], voters, scene.classes(), options.vote)
                            : far_fused[v].clone();
      refineWithSamMasks(fused, masks, scene.classes(), options.sam_iou);
      const fs::path file = folder / (views[v].stem + ".png");
      fs::create_directories(file.parent_path());
      writeImage(file, fused);
      progress.advance();
    });
  });
  nlohmann::json& record = run.stage("fusion");
  record = {{"status", "done"},
            {"labels", options.labels},
            {"segmenter", options.segmenter},
            {"altitude_offset_m", offset},
            {"small_object_vote",
             options.vote.enabled ? nlohmann::json{{"car_share", options.vote.car_share},
                                                   {"tree_share", options.vote.tree_share},
                                                   {"max_car_area_m2", options.vote.max_car_area_m2},
                                                   {"max_tree_area_m2", options.vote.max_tree_area_m2},
                                                   {"max_voters", options.vote.max_voters}}
                                  : nlohmann::json(false)},
            {"views", views.size()},
            {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}};
  run.save();
}

}  // namespace aerial_lift
