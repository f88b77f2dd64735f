#include "aerial_lift/fusion/photo_labels.h"

#include <filesystem>
#include <functional>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/fusion/segmenter_runner.h"
#include "aerial_lift/scene/camera_set.h"
#include "aerial_lift/scene/sam_masks.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

SegmenterCamera segmenterCamera(const Scene& scene, const View& view) {
  SegmenterCamera camera;
  camera.name = view.stem + fs::path(view.name).extension().string();
  camera.width = view.width(), camera.height = view.height();
  camera.fx = view.camera->fx(), camera.fy = view.camera->fy(), camera.cx = view.camera->cx(), camera.cy = view.camera->cy();
  modelPose(view, scene.georeference().modelToEnuTransform(), camera.rotation, camera.translation);
  return camera;
}

// Runs `label` on the photos batch by batch, writing into a temporary copy of `folder`.
std::size_t labelInBatches(const Scene& scene, const fs::path& folder, std::size_t batch, const std::string& stage,
                           const std::function<void(const std::vector<const View*>&, const std::vector<SegmenterCamera>&,
                                                    const std::vector<cv::Mat3b>&, const fs::path&)>& label) {
  const std::vector<View>& views = scene.views();
  fs::create_directories(folder.parent_path());
  writeDirectoryAtomically(folder, [&](const fs::path& out) {
    Progress progress(stage, views.size(), "photos");
    for (std::size_t begin = 0; begin < views.size(); begin += std::max<std::size_t>(1, batch)) {
      std::vector<const View*> chosen;
      std::vector<SegmenterCamera> cameras;
      std::vector<cv::Mat3b> images;
      for (std::size_t v = begin; v < std::min(views.size(), begin + std::max<std::size_t>(1, batch)); ++v) {
        chosen.push_back(&views[v]);
        cameras.push_back(segmenterCamera(scene, views[v]));
        images.push_back(scene.loadImage(views[v]));
      }
      label(chosen, cameras, images, out);
      progress.advance(chosen.size());
    }
  });
  return views.size();
}

}  // namespace

std::size_t labelPhotosWithSegmenter(const Scene& scene, const std::string& command, std::size_t batch) {
  return labelInBatches(scene, scene.root() / "labels" / "semantic", batch, "segment photos",
                        [&](const std::vector<const View*>& views, const std::vector<SegmenterCamera>& cameras,
                            const std::vector<cv::Mat3b>& images, const fs::path& out) {
                          const std::vector<cv::Mat1b> maps =
                              runSegmenter(command, cameras, images, scene.classes().count(), scene.root());
                          for (std::size_t k = 0; k < views.size(); ++k) writeImage(out / (views[k]->stem + ".png"), maps[k]);
                        });
}

std::size_t labelPhotosWithSam(const Scene& scene, const std::string& command, std::size_t batch) {
  return labelInBatches(
      scene, scene.root() / "labels" / "sam", batch, "SAM on photos",
      [&](const std::vector<const View*>& views, const std::vector<SegmenterCamera>& cameras,
          const std::vector<cv::Mat3b>& images, const fs::path& out) {
        runLabelCommand("SAM", command, cameras, images, scene.root(), [&](const fs::path& written) {
          for (const View* view : views) {
            fs::path file = written / (view->stem + ".png");
            if (!fs::exists(file)) file = written / (view->stem + ".json");
            if (!fs::exists(file)) throw fileError(written / (view->stem + ".png"), "not written by the SAM command (nor .json)");
            const SamMaskSet masks = readSamMasks(file);
            if (masks.size.width != view->width() || masks.size.height != view->height())
              throw fileError(file, "holds masks of " + std::to_string(masks.size.width) + "x" + std::to_string(masks.size.height) +
                                        ", the photo is " + std::to_string(view->width()) + "x" + std::to_string(view->height()));
            fs::copy_file(file, out / file.filename(), fs::copy_options::overwrite_existing);
          }
        });
      });
}

}  // namespace aerial_lift
