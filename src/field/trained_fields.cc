#include "aerial_lift/field/trained_fields.h"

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
    if (fields.instance_method == InstanceMethod::Contrastive && instance.meta().contains("centroids")) {
      const auto& centroids = instance.meta().at("centroids");
      const int dims = fields.instance->outputs();
      fields.instance_centroids.resize(dims, static_cast<Eigen::Index>(centroids.size()));
      for (std::size_t c = 0; c < centroids.size(); ++c)
        for (int d = 0; d < dims; ++d) fields.instance_centroids(d, static_cast<Eigen::Index>(c)) = centroids[c][d];
    }
  }
  return fields;
}

std::uint32_t TrainedFields::instanceId(const float* output) const {
  const int dims = instance->outputs();
  const Eigen::Map<const Eigen::VectorXf> value(output, dims);
  Eigen::Index best = 0;
  if (instance_method == InstanceMethod::LinearAssignment) {
    value.maxCoeff(&best);
    return static_cast<std::uint32_t>(best + 1);
  }
  if (instance_centroids.cols() == 0) return 0;
  (instance_centroids.colwise() - value).colwise().squaredNorm().minCoeff(&best);
  return static_cast<std::uint32_t>(best + 1);
}

}  // namespace aerial_lift
