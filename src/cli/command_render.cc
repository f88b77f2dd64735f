// aerial_lift render SCENE --run RUN --out DIR: RGB, depth, semantic and instance images from the
// fields, for the test or training views or for any pinhole cameras (cameras.json).

#include <filesystem>
#include <memory>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/field_renderer.h"
#include "aerial_lift/field/render_output.h"
#include "aerial_lift/scene/camera_set.h"
#include "aerial_lift/scene/scene.h"
#include "aerial_lift/scene/segmenter_protocol.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {
namespace fs = std::filesystem;

struct RenderOptions {
  std::string scene, run, out, views = "test", cameras;
};

void setupRender(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand("render", "Render RGB, depth, semantic and instance images from the fields");
  command->add_option("scene", o->scene, "Scene folder")->required();
  command->add_option("--run", o->run, "Run folder")->required();
  command->add_option("--out", o->out, "Output folder (replaced as a whole when complete)")->required();
  command->add_option("--views", o->views, "Views to render")->check(CLI::IsMember({"test", "train", "all"}));
  command->add_option("--cameras", o->cameras, "Render these pinhole cameras instead (segmenter-protocol cameras.json)");
  command->callback([o] {
    const Scene scene = Scene::open(o->scene, {false});
    const Run run = Run::open(o->run);
    const TrainedFields fields = TrainedFields::load(run);
    const FieldRenderer renderer(fields);
    std::unique_ptr<CameraSet> cameras;
    std::vector<const View*> views;
    if (!o->cameras.empty()) {
      cameras = std::make_unique<CameraSet>(readSegmenterCameras(o->cameras), scene.georeference().modelToEnuTransform());
      for (const View& v : cameras->views()) views.push_back(&v);
    } else {
      for (const View& v : scene.views())
        if (o->views == "all" || (o->views == "test") == v.test) views.push_back(&v);
    }
    if (views.empty()) throw Error("no views to render (the scene has no " + o->views + " views)");
    writeDirectoryAtomically(o->out, [&](const fs::path& folder) {
      Progress progress("render", views.size(), "views");
      for (const View* view : views) {
        writeRenderedView(folder, *view, renderer.render(*view), scene.classes(), scene.metresPerModelUnit());
        progress.advance();
      }
    });
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(render, setupRender);

}  // namespace aerial_lift::cli
