#include "aerial_lift/eval/scene_evaluation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "aerial_lift/analytics/inventory_io.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/eval/building_errors.h"
#include "aerial_lift/eval/confusion_matrix.h"
#include "aerial_lift/eval/image_metrics.h"
#include "aerial_lift/eval/panoptic_quality.h"
#include "aerial_lift/eval/seam_splits.h"
#include "aerial_lift/eval/true_buildings.h"
#include "aerial_lift/field/field_renderer.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/trained_fields.h"
#include "aerial_lift/geometry/polygon_boolean.h"
#include "aerial_lift/field/training_pixels.h"
#include "aerial_lift/lift/labelled_points.h"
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
          {"false_negatives", r.false_negatives},
          {"ids_per_true_building", r.predicted_per_true},
          {"true_buildings_per_id", r.true_per_predicted}};
}

// Building ids where `classes` says building, 0 elsewhere; the valid mask leaves unlabelled truth out.
void addBuildingSegments(SegmentOverlap& overlap, const cv::Mat& predicted_ids, const ViewTruth& truth) {
  const cv::Mat1b valid = truth.semantic != 0;
  overlap.add(predicted_ids, truth.instance, &valid);
}

// Per-view instance ids made unique across views (ids are local to a view).
void tagWithView(cv::Mat1i& ids, const View& view) {
  const int tag = static_cast<int>(view.index + 1) << 16;
  for (int& id : ids)
    if (id > 0) id |= tag;
}

// 2-D labels of every view against the truth: the scene's raw labels, or the fused ones of a run.
nlohmann::json evaluateLabels(const Scene& scene, const std::function<cv::Mat1b(const View&)>& labels_of) {
  const ClassTable& classes = scene.classes();
  ConfusionMatrix test_matrix(classes.count()), all_matrix(classes.count());
  Progress progress("eval 2-D labels", scene.views().size(), "views");
  int views_with_labels = 0;
  for (const View& view : scene.views()) {
    progress.advance();
    const cv::Mat1b labels = labels_of(view);
    if (labels.empty()) continue;
    ++views_with_labels;
    const ViewTruth truth = loadTruth(scene, view);
    all_matrix.add(labels, truth.semantic);
    if (view.test) test_matrix.add(labels, truth.semantic);
  }
  if (views_with_labels == 0) return nullptr;
  return {{"semantic_test_views", semanticFigures(test_matrix, classes)},
          {"semantic_all_views", semanticFigures(all_matrix, classes)}};
}

// 2-D building instance masks (ids local to each view unless `consistent_ids`, 0 = none) of the
// test views against the true building ids: the raw SAM masks where the raw labels say building,
// or grouped masks.
nlohmann::json evaluateInstanceLabels(const Scene& scene, const std::function<cv::Mat1i(const View&)>& ids_of,
                                      bool consistent_ids = false) {
  SegmentOverlap overlap(TrueZero::background);
  const auto views = scene.testViews();
  Progress progress("eval 2-D instances", views.size(), "views");
  for (const View* view : views) {
    cv::Mat1i ids = ids_of(*view);
    if (!consistent_ids) tagWithView(ids, *view);
    addBuildingSegments(overlap, ids, loadTruth(scene, *view));
    progress.advance();
  }
  return panopticFigures(overlap);
}

cv::Mat1i rawSamBuildingMasks(const Scene& scene, const View& view) {
  cv::Mat1i ids;
  scene.loadSamMasks(view).toIdMap().convertTo(ids, CV_32S);
  ids.setTo(0, scene.loadSemantic(view) != scene.classes().building());
  return ids;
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

// Pixels whose true surface lies inside the run's scene box, the only region the fields model:
// oblique views also see buildings beyond it, towards the horizon, that no field can label.
cv::Mat1b insideFieldBox(const View& view, const CameraRays& rays, const cv::Mat1f& true_depth, const SceneBox& box) {
  constexpr float kTolerance = 1.0f;  // metres: surfaces on the box's faces count as inside
  cv::Mat1b inside(true_depth.size(), 0);
  for (int p = 0; p < static_cast<int>(true_depth.total()); ++p) {
    const float depth = true_depth(p / true_depth.cols, p % true_depth.cols);
    if (depth <= 0) continue;
    const Ray ray = pixelRay(view, rays, p, box, depth);
    if (ray.t_far > ray.t_near && ray.guide_t >= ray.t_near - kTolerance && ray.guide_t <= ray.t_far + kTolerance)
      inside(p / inside.cols, p % inside.cols) = 255;
  }
  return inside;
}

nlohmann::json evaluateFields(const Scene& scene, const Run& run) {
  const TrainedFields fields = TrainedFields::load(run);
  const FieldRenderer renderer(fields);
  const ClassTable& classes = scene.classes();
  ConfusionMatrix semantic(classes.count());
  ConfusionMatrix semantic_all_pixels(classes.count());
  SegmentOverlap instances(TrueZero::background), instances_all_pixels(TrueZero::background);
  CameraRayCache rays;
  std::size_t labelled_pixels = 0, labelled_outside = 0;
  std::vector<double> psnrs, ssims, depth_errors, altitudes;
  const double ground = groundLevel(scene);
  const auto views = scene.testViews();
  Progress progress("eval fields", views.size(), "views");
  for (const View* view : views) {
    const RenderedView rendered = renderer.render(*view);
    ViewTruth truth = loadTruth(scene, *view);
    const cv::Mat3b image = scene.loadImage(*view);
    psnrs.push_back(psnr(rendered.rgb, image));
    ssims.push_back(ssim(rendered.rgb, image));
    if (!truth.depth.empty())
      for (int r = 0; r < truth.depth.rows; ++r)
        for (int c = 0; c < truth.depth.cols; ++c)
          if (truth.depth(r, c) > 0) depth_errors.push_back(std::abs(rendered.depth(r, c) - truth.depth(r, c)));
    if (std::isfinite(ground)) altitudes.push_back(view->center.z() - ground);
    if (!rendered.semantic.empty()) semantic_all_pixels.add(rendered.semantic, truth.semantic);
    if (!rendered.instance.empty()) addBuildingSegments(instances_all_pixels, rendered.instance, truth);
    if (!truth.depth.empty()) {
      const cv::Mat1b outside = insideFieldBox(*view, rays.get(*view->camera), truth.depth, fields.box) == 0;
      const int labelled = cv::countNonZero(truth.semantic);
      truth.semantic.setTo(0, outside);
      labelled_pixels += labelled;
      labelled_outside += labelled - cv::countNonZero(truth.semantic);
    }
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
  if (labelled_pixels > 0) out["labelled_pixels_outside_box_pct"] = 100.0 * labelled_outside / labelled_pixels;
  if (fields.semantic) {
    out["semantic"] = semanticFigures(semantic, classes);
    out["semantic_all_pixels"] = semanticFigures(semantic_all_pixels, classes);
  }
  if (fields.instance) {
    out["instance_pq"] = panopticFigures(instances);
    out["instance_pq_all_pixels"] = panopticFigures(instances_all_pixels);
  }
  return out;
}

// The labelled dense points against gt/points.ply (same order): 3-D mIoU and PQ^scene of the
// building ids over the points, and the (predicted, true) building matches by point overlap.
struct PointEvaluation {
  nlohmann::json figures;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> matches;
};

PointEvaluation evaluatePoints(const Scene& scene, const fs::path& labelled_path, const BlockPlan* seams) {
  const fs::path truth_path = scene.root() / "gt" / "points.ply";
  PlyReader labelled(labelled_path), truth(truth_path);
  if (labelled.count() != truth.count())
    throw fileError(labelled_path, "holds " + std::to_string(labelled.count()) + " points but " + truth_path.string() +
                                       " " + std::to_string(truth.count()) + ": query labels the scene's dense points");
  const ClassTable& classes = scene.classes();
  ConfusionMatrix semantic(classes.count());
  SegmentOverlap buildings(TrueZero::background);
  std::vector<std::uint32_t> predicted_ids, true_ids;
  std::optional<SeamSplitCounter> seam_splits;
  if (seams) seam_splits.emplace(*seams);
  PointChunk p, t;
  Progress progress("eval points", labelled.count(), "points");
  while (labelled.read(1 << 18, p)) {
    if (!truth.read(p.size(), t) || t.size() != p.size() || p.classes.empty() || p.building_ids.empty())
      throw fileError(labelled_path, "does not carry class and building_id for every point of the truth");
    semantic.add(p.classes.data(), t.classes.data(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (t.classes[i] == classes.unlabelled()) continue;
      predicted_ids.push_back(p.building_ids[i]);
      true_ids.push_back(t.building_ids[i]);
      if (seam_splits && t.building_ids[i] != 0)
        seam_splits->add(p.positions[i].x(), p.positions[i].y(), t.building_ids[i], p.building_ids[i]);
    }
    progress.advance(p.size());
  }
  buildings.add(predicted_ids.data(), true_ids.data(), predicted_ids.size());
  PointEvaluation evaluation{{{"semantic", semanticFigures(semantic, classes)}, {"building_pq", panopticFigures(buildings)}},
                             matchByOverlap(predicted_ids, true_ids)};
  if (seam_splits) evaluation.figures["seams"] = seam_splits->figures();
  return evaluation;
}

BuildingFacts factsOf(const Building& b) {
  return {b.id, b.footprint, b.ground_z, b.roof_z_max, b.height, b.footprint_area_m2};
}

// The run's building inventory against gt/buildings.geojson, over the true buildings of the survey
// area; buildings are matched by their points (IoU > 0.5).
nlohmann::json evaluateBuildings(const Scene& scene, const BuildingInventory& inventory,
                                 const std::vector<std::pair<std::uint32_t, std::uint32_t>>& point_matches) {
  const auto all_truth = readTrueBuildings(scene.root() / "gt" / "buildings.geojson", scene.georeference());
  std::map<std::uint32_t, const TrueBuilding*> truth_by_id;
  std::vector<BuildingFacts> truth, predicted;
  for (const TrueBuilding& t : all_truth) {
    if (!t.in_survey_area) continue;
    truth_by_id[t.id] = &t;
    truth.push_back({t.id, t.footprint, t.ground_z, t.roof_z_max, t.height, t.footprint_area_m2});
  }
  std::map<std::uint32_t, const Building*> predicted_by_id;
  for (const Building& b : inventory.buildings) {
    predicted_by_id[b.id] = &b;
    predicted.push_back(factsOf(b));
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> matches;
  std::vector<double> volume_errors;
  for (const auto& [predicted_id, true_id] : point_matches) {
    const auto t = truth_by_id.find(true_id);
    const auto b = predicted_by_id.find(predicted_id);
    if (t == truth_by_id.end() || b == predicted_by_id.end()) continue;
    matches.emplace_back(predicted_id, true_id);
    if (t->second->volume_m3 > 0)
      volume_errors.push_back(100.0 * std::abs(b->second->volume_m3 - t->second->volume_m3) / t->second->volume_m3);
  }
  const BuildingErrorSummary summary = compareBuildings(truth, predicted, matches);
  // Present: at least half the true footprint lies under the inventory's footprints (pieces count).
  MultiPolygon listed;
  for (const Building& b : inventory.buildings) listed.insert(listed.end(), b.footprint.begin(), b.footprint.end());
  int present = 0;
  for (const BuildingFacts& t : truth)
    present += !listed.empty() && intersectionArea(t.footprint, listed) >= 0.5 * area(t.footprint) ? 1 : 0;
  nlohmann::json grades = nlohmann::json::object();
  for (const Building& b : inventory.buildings) grades[b.quality.grade] = grades.value(b.quality.grade, 0) + 1;
  return {{"true_buildings_in_survey_area", summary.true_count},
          {"true_buildings_present", present},
          {"inventory_buildings", summary.predicted_count},
          {"inventory_by_quality", grades},
          {"inventory_left_out_at_the_survey_edge", inventory.survey.left_out},
          {"matched", summary.matched_count},
          {"matched_pct", 100.0 * summary.matched_fraction},
          {"median_footprint_iou", summary.median_footprint_iou},
          {"mean_footprint_iou", summary.mean_footprint_iou},
          {"median_abs_height_error_m", summary.median_abs_height_error_m},
          {"mean_abs_height_error_m", summary.mean_abs_height_error_m},
          {"median_abs_area_error_pct", summary.median_abs_area_error_pct},
          {"median_abs_volume_error_pct", median(volume_errors)}};
}

}  // namespace

nlohmann::json evaluateScene(const Scene& scene, const Run* run, const BlockPlan* seams) {
  if (!fs::is_directory(scene.root() / "gt"))
    throw fileError(scene.root() / "gt", "not found: eval needs the ground truth of a synthetic scene");
  nlohmann::json out = {{"scene", scene.root().string()}};
  out["raw_labels"] = evaluateLabels(scene, [&](const View& v) { return scene.loadSemantic(v); });
  if (!out["raw_labels"].is_null())
    out["raw_labels"]["sam_pq_test_views"] =
        evaluateInstanceLabels(scene, [&](const View& v) { return rawSamBuildingMasks(scene, v); });
  if (!run) return out;
  if (run->stageDone("fusion")) {
    const fs::path folder = run->labelsFolder("fused");
    out["fused_labels"] = evaluateLabels(
        scene, [&](const View& v) { return cv::Mat1b(readSingleChannelImage(folder / (v.stem + ".png"), CV_8U)); });
  }
  // Every grouping output of the run (group --output NAME records stage "group:NAME").
  for (const auto& [name, record] : run->stages().items()) {
    if (name.rfind("group:", 0) != 0 || record.value("status", "") != "done") continue;
    const fs::path folder = run->labelsFolder(name.substr(6));
    out["grouped_labels"][name.substr(6)] = evaluateInstanceLabels(scene, [&](const View& v) {
      cv::Mat1i ids;
      readSingleChannelImage(folder / (v.stem + ".png"), CV_16U).convertTo(ids, CV_32S);
      return ids;
    }, record.value("consistent_ids", false));
  }
  if (run->stageDone("geometry")) out["fields"] = evaluateFields(scene, *run);
  const fs::path labelled = labelledPointsPath(*run);
  if (fs::exists(labelled) && fs::exists(scene.root() / "gt" / "points.ply")) {
    PointEvaluation points = evaluatePoints(scene, labelled, seams);
    out["points"] = std::move(points.figures);
    if (fs::exists(run->inventoryPath()))
      out["buildings"] = evaluateBuildings(scene, readInventory(run->inventoryPath()), points.matches);
  }
  return out;
}

}  // namespace aerial_lift
