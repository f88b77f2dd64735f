#pragma once
// The geometry step of `bench train` split by phase: one batch of the trainer's size (rays of the
// training pixels, marched through the trained occupancy grid) taken through each part of the
// step on its own, timed over repeats — sampling, encoding forward, MLPs forward, compositing with
// the loss gradient, MLPs backward, encoding backward, Adam — so that the split adds up to a step
// without the timers inside the trainer (PyTorch's reference reports the same split).

#include <nlohmann/json.hpp>

namespace aerial_lift {

class RadianceField;
class OccupancyGrid;
class SceneBox;
class TrainingPixels;
struct GeometryTrainingConfig;

nlohmann::json timeGeometryPhases(const TrainingPixels& pixels, const SceneBox& box, RadianceField& field,
                                  const OccupancyGrid& occupancy, const GeometryTrainingConfig& config, int repeats);

}  // namespace aerial_lift
