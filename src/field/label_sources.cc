#include "aerial_lift/field/label_sources.h"

#include <filesystem>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "aerial_lift/field/pixel_region.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace fs = std::filesystem;
namespace {

cv::Mat readSized(const fs::path& path, const View& view, int depth) {
  if (!fs::exists(path)) throw fileError(path, "not found");
  const cv::Mat labels = readSingleChannelImage(path, depth);
  if (labels.cols != view.width() || labels.rows != view.height())
    throw fileError(path, "is " + std::to_string(labels.cols) + "x" + std::to_string(labels.rows) + " but view " +
                              view.name + " is " + std::to_string(view.width()) + "x" + std::to_string(view.height()));
  return labels;
}

SemanticSource semanticFiles(const Scene& scene, const Run& run, const std::string& kind) {
  if (kind == "raw")
    return [&scene](const View& view) {
      const cv::Mat1b labels = scene.loadSemantic(view);
      if (labels.empty()) throw fileError(scene.root() / "labels" / "semantic" / (view.stem + ".png"), "not found");
      return labels;
    };
  if (kind == "fused") {
    const fs::path folder = run.labelsFolder("fused");
    if (!fs::is_directory(folder)) throw fileError(folder, "not found (run aerial_lift fuse first)");
    return [folder](const View& view) { return cv::Mat1b(readSized(folder / (view.stem + ".png"), view, CV_8U)); };
  }
  if (kind == "gt") {
    const fs::path folder = scene.root() / "gt" / "semantic";
    return [folder](const View& view) { return cv::Mat1b(readSized(folder / (view.stem + ".png"), view, CV_8U)); };
  }
  throw Error("unknown semantic labels \"" + kind + "\" (use raw, fused or gt)");
}

}  // namespace

SemanticSource semanticSource(const Scene& scene, const Run& run, const std::string& kind) {
  SemanticSource files = semanticFiles(scene, run, kind);
  if (!run.clipsPixelsToBox()) return files;
  return [files, &scene, box = run.box()](const View& view) {
    cv::Mat1b labels = files(view).clone();
    labels.setTo(0, pixelsInRegion(scene, view, box) == 0);
    return labels;
  };
}

InstanceLabels instanceLabels(const Scene& scene, const Run& run, const std::string& kind,
                              const SemanticSource& semantic, const std::vector<const View*>& views) {
  InstanceLabels labels;
  labels.views = views;
  const auto group = run.stages().find("group:" + kind);
  labels.consistent_across_views =
      kind == "gt" || (group != run.stages().end() && group->value("consistent_ids", false));
  const fs::path folder = kind == "gt" ? scene.root() / "gt" / "instance" : run.labelsFolder(kind);
  if (kind != "sam" && !fs::is_directory(folder))
    throw fileError(folder, "not found (instance labels are sam, gt, or the output of aerial_lift group)");
  const int building = scene.classes().building();
  for (const View* view : views) {
    cv::Mat1i ids;
    if (kind == "sam") {
      scene.loadSamMasks(*view).toIdMap().convertTo(ids, CV_32S);
    } else {
      readSized(folder / (view->stem + ".png"), *view, CV_16U).convertTo(ids, CV_32S);
    }
    if (kind != "gt") {
      const cv::Mat1b classes = semantic(*view);
      ids.setTo(0, classes != building);
    }
    labels.ids.push_back(ids);
  }
  return labels;
}

}  // namespace aerial_lift
