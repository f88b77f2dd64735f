#pragma once
// The fields of a run loaded from its checkpoints, for rendering and querying: the radiance field
// with its occupancy grid, and the semantic and instance fields of the stages that are done (with
// the instance method and the building prototypes of the instance field).

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/field/instance_prototypes.h"
#include "aerial_lift/field/instance_trainer.h"
#include "aerial_lift/field/label_field.h"
#include "aerial_lift/field/occupancy_grid.h"
#include "aerial_lift/field/radiance_field.h"
#include "aerial_lift/field/ray_marcher.h"
#include "aerial_lift/field/run.h"

namespace aerial_lift {

struct TrainedFields {
  SceneBox box;
  MarchingConfig marching;
  std::unique_ptr<RadianceField> radiance;
  std::vector<std::string> appearance_images;  // the photos with an appearance code, in code order
  std::unique_ptr<OccupancyGrid> occupancy;
  std::unique_ptr<LabelField> semantic;  // null until the semantic stage is done
  std::unique_ptr<LabelField> instance;  // null until the instance stage is done
  InstanceMethod instance_method = InstanceMethod::Contrastive;
  InstancePrototypes instance_prototypes;  // the buildings the instance field tells apart
  int building_class = 1;

  // Loads every finished stage; Error when the geometry stage is not done.
  static TrainedFields load(const Run& run);
  // The index of the named photo's appearance code, -1 (the mean code) for any other view.
  int appearanceIndex(const std::string& image_name) const;
  // Building id of an instance output at a surface point (normalised box coordinates): prototype
  // index + 1; 0 = none.
  std::uint32_t instanceId(const float* output, const Eigen::Vector3f& position) const;
};

// Building the fields of a stage from the record run.json keeps for it.
std::unique_ptr<RadianceField> makeRadianceField(const nlohmann::json& geometry_record, const SceneBox& box,
                                                 std::uint64_t seed);
std::unique_ptr<OccupancyGrid> makeOccupancyGrid(const nlohmann::json& geometry_record, const SceneBox& box);
std::unique_ptr<LabelField> makeLabelField(const nlohmann::json& record, const RadianceField& radiance,
                                           const SceneBox& box, std::uint64_t seed);

}  // namespace aerial_lift
