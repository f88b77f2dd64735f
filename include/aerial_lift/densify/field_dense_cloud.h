#pragma once
// A dense cloud without MVS: the trained radiance field's depth of every training view (rendered once
// and kept, rendered_depth.h), fused across views as stereo_fusion does (depth_map_fusion.h).
// The run keeps it as RUN/points/field_dense.ply — in the model frame, as COLMAP's fused.ply — and
// query labels it where the scene has no dense cloud of its own; on a scene with MVS it can be
// compared with that cloud.

#include <filesystem>

#include <nlohmann/json.hpp>

#include "aerial_lift/densify/depth_map_fusion.h"

namespace aerial_lift {

class Run;
class Scene;

struct FieldCloudOptions {
  DepthFusionOptions fusion;
};

std::filesystem::path fieldDenseCloudPath(const Run& run);

// Renders, fuses and writes the cloud and records stage "densify" in run.json, with the figures it
// returns: views, points back-projected, consistent, kept, and the median and 90th-percentile
// distance from the scene's SfM points (tracks of 3 photos or more) to the cloud, an independent
// check. Error when the geometry stage is not done.
nlohmann::json densifyRun(const Scene& scene, Run& run, const FieldCloudOptions& options = {});

}  // namespace aerial_lift
