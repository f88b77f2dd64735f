#pragma once
// A run folder: everything one scene's training and label processing produce. run.json records the
// scene, the field box and seed, and per stage (geometry, semantic, instance) its configuration,
// its status and figures; checkpoints/<stage>.ckpt hold the trained state. run.json is rewritten
// atomically after every change, so a killed process leaves a consistent run to resume.
//
// A run made from outside point files (analyse --points) has no scene and no box: run.json records
// its source files instead, and the run keeps its own georeference and class table (geo.json,
// classes.json) where a scene run takes the scene's.
//
//   RUN/run.json
//   RUN/checkpoints/{geometry,semantic,instance}.ckpt
//   RUN/labels/fused/<stem>.png, RUN/labels/groups/<stem>.png   (label fusion and grouping)
//   RUN/depth/<view name>.bin                                      (rendered depth, fusion and grouping)
//   RUN/points/labelled.ply                                        (query)
//   RUN/buildings/inventory.json                                   (analyse)
//   RUN/eval.json                                                  (eval, for the report)
//   RUN/geo.json, RUN/classes.json                                 (runs from point files)

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "aerial_lift/field/scene_box.h"

namespace aerial_lift {

class Scene;

class Run {
 public:
  // Opens RUN, or creates it for `scene` (computing the field box) when it does not exist yet.
  static Run openOrCreate(const std::filesystem::path& folder, const Scene& scene, std::uint64_t seed);
  // Opens RUN, or creates it, as the run of one block of a survey in blocks (blocks/block_run.h):
  // its field box is `box`, and `block` (id, clip_pixels) is recorded with it.
  static Run openOrCreateBlock(const std::filesystem::path& folder, const Scene& scene, std::uint64_t seed,
                               const SceneBox& box, const nlohmann::json& block);
  // Opens RUN as a run from point files, or creates it; records `source` (the files, CRS, ...).
  // Error when RUN is a run of a scene.
  static Run openOrCreateForPoints(const std::filesystem::path& folder, const nlohmann::json& source);
  // Opens an existing run; Error when RUN/run.json is missing or malformed.
  static Run open(const std::filesystem::path& folder);

  const std::filesystem::path& folder() const { return folder_; }
  // The run's name: its folder's (canonical) name, the key of its rows in databases.
  std::string name() const { return std::filesystem::weakly_canonical(folder_).filename().string(); }
  bool hasScene() const { return json_.contains("scene"); }
  // Error naming run.json for a run from point files.
  std::filesystem::path sceneFolder() const;
  // The field box (a scene run's; empty for a run from point files).
  const SceneBox& box() const { return box_; }
  // Arbitrary run-level records other than stages ("source", "footprints", "coverage"); null when absent.
  const nlohmann::json& record(const std::string& key) const;
  void setRecord(const std::string& key, nlohmann::json value);
  std::uint64_t seed() const { return json_.value("seed", std::uint64_t{1}); }
  // Whether the fields train only on pixels whose surface lies in the box (a block of several: the
  // rest of each photo is other blocks' work).
  bool clipsPixelsToBox() const;

  // The record of a stage ("geometry", "semantic", "instance"); created empty on first use.
  nlohmann::json& stage(const std::string& name);
  const nlohmann::json* findStage(const std::string& name) const;
  // Every stage record by name.
  const nlohmann::json& stages() const { return json_.at("stages"); }
  bool stageDone(const std::string& name) const;
  std::filesystem::path checkpointPath(const std::string& stage) const;
  // RUN/labels/<kind> (the labels folder itself is created with the run).
  std::filesystem::path labelsFolder(const std::string& kind) const { return folder_ / "labels" / kind; }
  std::filesystem::path inventoryPath() const { return folder_ / "buildings" / "inventory.json"; }
  std::filesystem::path evalPath() const { return folder_ / "eval.json"; }
  std::filesystem::path georeferencePath() const { return folder_ / "geo.json"; }
  std::filesystem::path classesPath() const { return folder_ / "classes.json"; }

  void save() const;

 private:
  std::filesystem::path folder_;
  nlohmann::json json_;
  SceneBox box_;

  // A new run folder and record (not saved yet).
  static Run create(const std::filesystem::path& folder, const Scene& scene, std::uint64_t seed, const SceneBox& box);
};

}  // namespace aerial_lift
