#include "aerial_lift/eval/scene_evaluation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <opencv2/imgproc.hpp>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/eval/confusion_matrix.h"
#include "aerial_lift/eval/image_metrics.h"
#include "aerial_lift/eval/panoptic_quality.h"
#include "aerial_lift/field/field_renderer.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/trained_fields.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/scene/depth_map.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace fs = std::filesystem;
namespace {

// Ground truth of one view of a synthetic scene.
struct ViewTruth {
  cv::Mat1b semantic;
  cv::Mat1w instance;
  cv::Mat1f depth;  // metres, 0 = none
};

ViewTruth loadTruth(const Scene& scene, const View& view) {
  const fs::path gt = scene.root() / "gt";
  ViewTruth truth;
  truth.semantic = readSingleChannelImage(gt / "semantic" / (view.stem + ".png"), CV_8U);
  truth.instance = readSingleChannelImage(gt / "instance" / (view.stem + ".png"), CV_16U);
  const fs::path depth = gt / "depth" / (view.name + ".geometric.bin");
  if (fs::exists(depth)) truth.depth = readColmapDepthMap(depth) * static_cast<float>(scene.metresPerModelUnit());
  return truth;
}

nlohmann::json classIous(const ConfusionMatrix& matrix, const ClassTable& classes) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& c : classes.classes()) {
    if (c.id == classes.unlabelled()) continue;
    const double iou = matrix.iou(c.id);
    if (std::isfinite(iou)) out[c.name] = 100.0 * iou;
  }
  return out;
}

nlohmann::json semanticFigures(const ConfusionMatrix& matrix, const ClassTable& classes) {
  return {{"miou", 100.0 * matrix.meanIou()},
          {"accuracy", 100.0 * matrix.accuracy()},
          {"building_iou", 100.0 * matrix.iou(classes.building())},
          {"class_iou", classIous(matrix, classes)}};
}

nlohmann::json panopticFigures(const SegmentOverlap& overlap) {
  const PanopticResult r = overlap.result();
  return {{"pq", 100.0 * r.pq},
          {"sq", 100.0 * r.sq},
          {"rq", 100.0 * r.rq},
          {"true_positives", r.true_positives},
          {"false_positives", r.false_positives},
          {"false_negatives", r.false_negatives}};
}

// Building ids where `classes` says building, 0 elsewhere; the valid mask leaves unlabelled truth out.
void addBuildingSegments(SegmentOverlap& overlap, const cv::Mat& predicted_ids, const ViewTruth& truth) {
  const cv::Mat1b valid = truth.semantic != 0;
  overlap.add(predicted_ids, truth.instance, &valid);
}

// 2-D labels of every view against the truth: the scene's raw labels, or the fused ones of a run.
nlohmann::json evaluateLabels(const Scene& scene, const std::function<cv::Mat1b(const View&)>& labels_of,
                              bool with_sam) {
  const ClassTable& classes = scene.classes();
  ConfusionMatrix test_matrix(classes.count()), all_matrix(classes.count());
  SegmentOverlap sam(TrueZero::background);
  Progress progress("eval 2-D labels", scene.views().size(), "views");
  int views_with_labels = 0;
  for (const View& view : scene.views()) {
    progress.advance();
    const cv::Mat1b labels = labels_of(view);
    if (labels.empty()) continue;
    ++views_with_labels;
    const ViewTruth truth = loadTruth(scene, view);
    all_matrix.add(labels, truth.semantic);
    if (!view.test) continue;
    test_matrix.add(labels, truth.semantic);
    if (!with_sam) continue;
    // Raw SAM masks as instances: ids made unique per view, kept where the raw labels say building.
    cv::Mat1i ids;
    scene.loadSamMasks(view).toIdMap().convertTo(ids, CV_32S);
    ids.setTo(0, labels != classes.building());
    const int tag = static_cast<int>(view.index + 1) << 16;
    for (int& id : ids)
      if (id > 0) id |= tag;
    addBuildingSegments(sam, ids, truth);
  }
  if (views_with_labels == 0) return nullptr;
  nlohmann::json out = {{"semantic_test_views", semanticFigures(test_matrix, classes)},
                        {"semantic_all_views", semanticFigures(all_matrix, classes)}};
  if (with_sam) out["sam_pq_test_views"] = panopticFigures(sam);
  return out;
}

double median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// Height of the ground under the survey: the median ENU z of the truly ground dense points.
double groundLevel(const Scene& scene) {
  const fs::path truth_path = scene.root() / "gt" / "points.ply";
  if (!scene.hasDensePoints() || !fs::exists(truth_path)) return std::nan("");
  auto dense = scene.openDensePoints();
  PlyReader truth(truth_path);
  PointChunk points, labels;
  std::vector<double> heights;
  while (dense->read(1 << 16, points) && truth.read(points.size(), labels))
    for (std::size_t i = 0; i < points.size(); i += 7)
      if (labels.classes[i] == scene.classes().ground()) heights.push_back(points.positions[i].z());
  return median(heights);
}

nlohmann::json evaluateFields(const Scene& scene, const Run& run) {
  const TrainedFields fields = TrainedFields::load(run);
  const FieldRenderer renderer(fields);
  const ClassTable& classes = scene.classes();
  ConfusionMatrix semantic(classes.count());
  SegmentOverlap instances(TrueZero::background);
  std::vector<double> psnrs, ssims, depth_errors, altitudes;
  const double ground = groundLevel(scene);
  const auto views = scene.testViews();
  Progress progress("eval fields", views.size(), "views");
  for (const View* view : views) {
    const RenderedView rendered = renderer.render(*view);
    const ViewTruth truth = loadTruth(scene, *view);
    const cv::Mat3b image = scene.loadImage(*view);
    psnrs.push_back(psnr(rendered.rgb, image));
    ssims.push_back(ssim(rendered.rgb, image));
    if (!truth.depth.empty())
      for (int r = 0; r < truth.depth.rows; ++r)
        for (int c = 0; c < truth.depth.cols; ++c)
          if (truth.depth(r, c) > 0) depth_errors.push_back(std::abs(rendered.depth(r, c) - truth.depth(r, c)));
    if (std::isfinite(ground)) altitudes.push_back(view->center.z() - ground);
    if (!rendered.semantic.empty()) semantic.add(rendered.semantic, truth.semantic);
    if (!rendered.instance.empty()) addBuildingSegments(instances, rendered.instance, truth);
    progress.advance();
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? std::nan("") : s / v.size();
  };
  nlohmann::json out = {{"test_views", views.size()}, {"psnr", mean(psnrs)}, {"ssim", mean(ssims)}};
  if (!depth_errors.empty()) {
    const double error = median(depth_errors);
    out["depth_median_abs_error_m"] = error;
    if (!altitudes.empty()) {
      out["camera_altitude_m"] = mean(altitudes);
      out["depth_median_abs_error_pct_of_altitude"] = 100.0 * error / mean(altitudes);
    }
  }
  if (fields.semantic) out["semantic"] = semanticFigures(semantic, classes);
  if (fields.instance) out["instance_pq"] = panopticFigures(instances);
  return out;
}

}  // namespace

nlohmann::json evaluateScene(const Scene& scene, const Run* run) {
  if (!fs::is_directory(scene.root() / "gt"))
    throw fileError(scene.root() / "gt", "not found: eval needs the ground truth of a synthetic scene");
  nlohmann::json out = {{"scene", scene.root().string()}};
  out["raw_labels"] = evaluateLabels(scene, [&](const View& v) { return scene.loadSemantic(v); }, true);
  if (run && run->stageDone("fusion")) {
    const fs::path folder = run->labelsFolder("fused");
    out["fused_labels"] = evaluateLabels(
        scene, [&](const View& v) { return cv::Mat1b(readSingleChannelImage(folder / (v.stem + ".png"), CV_8U)); },
        false);
  }
  if (run && run->stageDone("geometry")) out["fields"] = evaluateFields(scene, *run);
  return out;
}

}  // namespace aerial_lift
