#include "aerial_lift/field/trained_fields.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "aerial_lift/core/error.h"
#include "aerial_lift/field/checkpoint.h"
#include "aerial_lift/field/geometry_trainer.h"

namespace aerial_lift {

std::unique_ptr<RadianceField> makeRadianceField(const nlohmann::json& record, const SceneBox& box,
                                                 std::uint64_t seed) {
  return std::make_unique<RadianceField>(RadianceFieldConfig::fromJson(record.at("field")), box, seed);
}

std::unique_ptr<OccupancyGrid> makeOccupancyGrid(const nlohmann::json& record, const SceneBox& box) {
  const auto training = GeometryTrainingConfig::fromJson(record.at("training"));
  return std::make_unique<OccupancyGrid>(training.occupancy, box.extent(), training.marching.min_step);
}

std::unique_ptr<LabelField> makeLabelField(const nlohmann::json& record, const RadianceField& radiance,
                                           const SceneBox& box, std::uint64_t seed) {
  return std::make_unique<LabelField>(LabelFieldConfig::fromJson(record.at("field")),
                                      radiance.config().geometry_features, box.extent(), seed);
}

TrainedFields TrainedFields::load(const Run& run) {
  if (!run.stageDone("geometry"))
    throw fileError(run.folder(), "the geometry stage is not trained yet (run aerial_lift train first)");
  TrainedFields fields;
  fields.box = run.box();
  const nlohmann::json& geometry = *run.findStage("geometry");
  fields.marching = GeometryTrainingConfig::fromJson(geometry.at("training")).marching;
  fields.radiance = makeRadianceField(geometry, fields.box, run.seed());
  fields.occupancy = makeOccupancyGrid(geometry, fields.box);
  const Checkpoint checkpoint = Checkpoint::read(run.checkpointPath("geometry"));
  checkpoint.get("field.grid", fields.radiance->grid().parameters());
  checkpoint.get("field.density", fields.radiance->densityNetwork().parameters());
  checkpoint.get("field.colour", fields.radiance->colourNetwork().parameters());
  checkpoint.get("field.background", fields.radiance->background());
  if (!fields.radiance->appearanceCodes().empty()) {
    checkpoint.get("field.appearance", fields.radiance->appearanceCodes());
    fields.appearance_images = geometry.at("appearance_images").get<std::vector<std::string>>();
  }
  checkpoint.get("occupancy", fields.occupancy->densities());
  fields.occupancy->rebuildBits();

  if (run.stageDone("semantic")) {
    const nlohmann::json& record = *run.findStage("semantic");
    fields.semantic = makeLabelField(record, *fields.radiance, fields.box, run.seed() + 10);
    const Checkpoint semantic = Checkpoint::read(run.checkpointPath("semantic"));
    semantic.get("semantic.grid", fields.semantic->grid().parameters());
    semantic.get("semantic.network", fields.semantic->network().parameters());
    fields.building_class = record.value("building_class", 1);
  }
  if (run.stageDone("instance")) {
    const nlohmann::json& record = *run.findStage("instance");
    fields.instance = makeLabelField(record, *fields.radiance, fields.box, run.seed() + 20);
    fields.instance_method = instanceMethodFromName(record.at("training").at("method").get<std::string>());
    const Checkpoint instance = Checkpoint::read(run.checkpointPath("instance"));
    instance.get("instance.grid", fields.instance->grid().parameters());
    instance.get("instance.network", fields.instance->network().parameters());
    if (!instance.meta().contains("prototypes"))
      throw fileError(run.checkpointPath("instance"), "has no building prototypes (an older aerial_lift wrote it: train "
                                                      "the instance stage in a new run, e.g. with --geometry-from)");
    try {
      fields.instance_prototypes =
          InstancePrototypes::fromJson(instance.meta().at("prototypes"), fields.instance->outputs());
    } catch (const std::exception& e) {  // malformed prototypes: name the checkpoint
      throw fileError(run.checkpointPath("instance"), e.what());
    }
  }
  return fields;
}

int TrainedFields::appearanceIndex(const std::string& image_name) const {
  const auto found = std::find(appearance_images.begin(), appearance_images.end(), image_name);
  return found == appearance_images.end() ? -1 : static_cast<int>(found - appearance_images.begin());
}

std::uint32_t TrainedFields::instanceId(const float* output, const Eigen::Vector3f& position) const {
  const Eigen::Vector2d xy = box.toEnu(position).head<2>();
  return instance_prototypes.id(comparableInstanceOutput(instance_method, output, instance->outputs()).data(), xy);
}

}  // namespace aerial_lift
