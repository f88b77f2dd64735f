#include "aerial_lift/fusion/rendered_depth.h"

#include "aerial_lift/field/field_renderer.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/scene/depth_map.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace fs = std::filesystem;

fs::path renderedDepthFolder(const Run& run) { return run.folder() / "depth"; }

namespace {
fs::path depthPath(const Run& run, const View& view) { return renderedDepthFolder(run) / (view.name + ".bin"); }
}  // namespace

void writeRenderedDepth(const Run& run, const View& view, const cv::Mat1f& depth_metres) {
  const fs::path path = depthPath(run, view);
  fs::create_directories(path.parent_path());
  writeColmapDepthMap(path, depth_metres);
}

cv::Mat1f renderedDepth(const Run& run, const View& view, const FieldRenderer& renderer) {
  const fs::path path = depthPath(run, view);
  if (fs::exists(path)) {
    cv::Mat1f depth = readColmapDepthMap(path);
    if (depth.cols == view.width() && depth.rows == view.height()) return depth;
  }
  cv::Mat1f depth = renderer.render(view, RenderContent::kGeometryOnly).depth;
  writeRenderedDepth(run, view, depth);
  return depth;
}

}  // namespace aerial_lift
