#include "tiny_scene.h"

#include <memory>

#include "aerial_lift/core/progress.h"
#include "aerial_lift/synth/city_json.h"
#include "aerial_lift/synth/synth_scene.h"
#include "test_support.h"

namespace aerial_lift::testing {

const std::filesystem::path& tinyScene() {
  static const std::unique_ptr<TempDir> dir = [] {
    Progress::setQuiet(true);
    auto folder = std::make_unique<TempDir>();
    SynthOptions options;
    options.preset = "tiny";
    options.seed = kTinySeed;
    options.out = folder->path() / "tiny";
    generateSyntheticScene(options);
    return folder;
  }();
  static const std::filesystem::path path = dir->path() / "tiny";
  return path;
}

const City& tinyCity() {
  static const City city = readCityJson(tinyScene() / "gt" / "city.json");
  return city;
}

}  // namespace aerial_lift::testing
