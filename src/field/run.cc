#include "aerial_lift/field/run.h"

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace fs = std::filesystem;

Run Run::openOrCreate(const fs::path& folder, const Scene& scene, std::uint64_t seed) {
  if (fs::exists(folder / "run.json")) {
    Run run = open(folder);
    const fs::path recorded = fs::weakly_canonical(run.sceneFolder());
    if (recorded != fs::weakly_canonical(scene.root()))
      throw fileError(folder / "run.json", "this run belongs to scene " + recorded.string() + ", not " +
                                               fs::weakly_canonical(scene.root()).string());
    return run;
  }
  Run run = create(folder, scene, seed, SceneBox::fromScene(scene));
  run.save();
  return run;
}

Run Run::openOrCreateBlock(const fs::path& folder, const Scene& scene, std::uint64_t seed, const SceneBox& box,
                           const nlohmann::json& block) {
  if (fs::exists(folder / "run.json")) return openOrCreate(folder, scene, seed);
  Run run = create(folder, scene, seed, box);
  run.json_["block"] = block;
  run.save();
  return run;
}

Run Run::create(const fs::path& folder, const Scene& scene, std::uint64_t seed, const SceneBox& box) {
  std::error_code ec;
  fs::create_directories(folder / "checkpoints", ec);
  fs::create_directories(folder / "labels", ec);
  if (ec) throw fileError(folder, "cannot be created: " + ec.message());
  Run run;
  run.folder_ = folder;
  run.box_ = box;
  run.json_ = {{"format", "aerial_lift run 1"},
               {"scene", fs::absolute(scene.root()).lexically_normal().string()},
               {"seed", seed},
               {"box", run.box_.toJson()},
               {"stages", nlohmann::json::object()}};
  return run;
}

Run Run::openOrCreateForPoints(const fs::path& folder, const nlohmann::json& source) {
  Run run;
  if (fs::exists(folder / "run.json")) {
    run = open(folder);
    if (run.hasScene())
      throw fileError(folder / "run.json", "is a run of scene " + run.sceneFolder().string() +
                                               ", not of point files: choose another --out");
  } else {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw fileError(folder, "cannot be created: " + ec.message());
    run.folder_ = folder;
    run.json_ = {{"format", "aerial_lift run 1"}, {"seed", 1}, {"stages", nlohmann::json::object()}};
  }
  run.json_["source"] = source;
  run.save();
  return run;
}

Run Run::open(const fs::path& folder) {
  const fs::path file = folder / "run.json";
  if (!fs::exists(file)) throw fileError(folder, "not a run folder (no run.json; train the fields first)");
  Run run;
  run.folder_ = folder;
  run.json_ = readJsonFile(file);
  try {
    if (run.hasScene()) {
      run.box_ = SceneBox::fromJson(run.json_.at("box"));
      run.json_.at("scene").get<std::string>();
    } else {
      run.json_.at("source").at("points");
    }
    if (!run.json_.contains("stages")) run.json_["stages"] = nlohmann::json::object();
  } catch (const nlohmann::json::exception& e) {
    throw fileError(file, std::string("malformed run record: ") + e.what());
  }
  return run;
}

fs::path Run::sceneFolder() const {
  if (!hasScene())
    throw fileError(folder_ / "run.json", "this run was made from point files (analyse --points), not from a scene");
  return json_.at("scene").get<std::string>();
}

bool Run::clipsPixelsToBox() const {
  const auto block = json_.find("block");
  return block != json_.end() && block->value("clip_pixels", false);
}

const nlohmann::json& Run::record(const std::string& key) const {
  static const nlohmann::json kNull;
  const auto found = json_.find(key);
  return found == json_.end() ? kNull : *found;
}

void Run::setRecord(const std::string& key, nlohmann::json value) { json_[key] = std::move(value); }

nlohmann::json& Run::stage(const std::string& name) {
  auto& stages = json_["stages"];
  if (!stages.contains(name)) stages[name] = nlohmann::json::object();
  return stages[name];
}

const nlohmann::json* Run::findStage(const std::string& name) const {
  const auto& stages = json_.at("stages");
  return stages.contains(name) ? &stages.at(name) : nullptr;
}

bool Run::stageDone(const std::string& name) const {
  const nlohmann::json* record = findStage(name);
  return record && record->value("status", "") == "done";
}

fs::path Run::checkpointPath(const std::string& stage) const { return folder_ / "checkpoints" / (stage + ".ckpt"); }

void Run::save() const { writeJsonFile(folder_ / "run.json", json_); }

}  // namespace aerial_lift
