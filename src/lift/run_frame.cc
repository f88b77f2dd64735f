#include "aerial_lift/lift/run_frame.h"

#include "aerial_lift/core/json_file.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {

RunFrame openRunFrame(const Run& run) {
  if (run.hasScene()) {
    const Scene scene = Scene::open(run.sceneFolder(), {false});
    return {scene.georeference(), scene.classes()};
  }
  return {Georeference::fromJsonFile(run.georeferencePath()), ClassTable::fromJsonFile(run.classesPath())};
}

void writeRunFrame(const Run& run, const RunFrame& frame) {
  writeJsonFile(run.georeferencePath(), frame.georeference.toJson());
  writeJsonFile(run.classesPath(), frame.classes.toJson());
}

}  // namespace aerial_lift
