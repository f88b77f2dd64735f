#pragma once
// The query stage of a run: the scene's dense points (or another cloud) labelled from the trained
// fields, building ids cleaned — or taken from the official footprints recorded with the run
// (run_footprints.h) — written to RUN/points/labelled.ply and recorded in run.json.

#include <string>

#include "aerial_lift/analytics/building_id_cleanup.h"
#include "aerial_lift/lift/point_query.h"

namespace aerial_lift {

class Run;
class Scene;

// `points_file` empty: the scene's dense cloud; else a .ply or .las in the model frame.
QueryStatistics queryRun(const Scene& scene, Run& run, const std::string& points_file = "",
                         const BuildingCleanupOptions& cleanup = {});

}  // namespace aerial_lift
