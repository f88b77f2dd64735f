#pragma once
// The query stage of a run: the scene's dense points (or another cloud) labelled from the trained
// fields, building ids cleaned — or taken from the official footprints recorded with the run
// (run_footprints.h) — written to RUN/points/labelled.ply and recorded in run.json.

#include <nlohmann/json.hpp>
#include <string>

#include "aerial_lift/analytics/building_id_cleanup.h"
#include "aerial_lift/lift/point_query.h"

namespace aerial_lift {

class Run;
class Scene;

// `points_file` empty: the scene's dense cloud, or without one the field's (RUN/points/field_dense.ply,
// densify); else a .ply or .las in the model frame.
QueryStatistics queryRun(const Scene& scene, Run& run, const std::string& points_file = "",
                         const BuildingCleanupOptions& cleanup = {});

// The rest of the query for a labelled cloud (`statistics` of how it was labelled, from
// `source_name`): building ids from the recorded footprints or cleaned, the cloud written and the
// stage recorded (with `extra` added to its record). A survey in blocks ends its join with it.
void writeQueryResult(const Scene& scene, Run& run, PointChunk& labelled, const QueryStatistics& statistics,
                      const std::string& source_name, const BuildingCleanupOptions& cleanup = {},
                      const nlohmann::json& extra = nlohmann::json::object());

// For a run without a semantic field (a survey without labels): the same cloud, in ENU with its
// colours, every point unlabelled and without a building, as RUN/points/labelled.ply, so that it
// exports like a labelled one (stage "query" records labels "none"). Returns the point count.
std::uint64_t writeUnlabelledCloud(const Scene& scene, Run& run);

}  // namespace aerial_lift
