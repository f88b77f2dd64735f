#pragma once
// The query stage of a run: the scene's dense points (or another cloud) labelled from the trained
// fields, building ids cleaned — or taken from the official footprints recorded with the run
// (run_footprints.h) — written to RUN/points/labelled.ply and recorded in run.json.

#include <nlohmann/json.hpp>
#include <string>

#include "aerial_lift/analytics/building_id_cleanup.h"
#include "aerial_lift/lift/point_query.h"
#include "aerial_lift/pointcloud/point_source.h"

namespace aerial_lift {

class Run;
class Scene;

// `points_file` empty: the scene's dense cloud, or without one the field's (RUN/points/field_dense.ply,
// densify); else a .ply or .las in the model frame.
QueryStatistics queryRun(const Scene& scene, Run& run, const std::string& points_file = "",
                         const BuildingCleanupOptions& cleanup = {});

// The rest of the query for points streaming from `labelled` (ENU, classes and building ids as
// labelled): building ids from the recorded footprints or cleaned, and the cloud written to
// RUN/points/labelled.ply. Only the building points are held together (the ids need them all);
// the cloud streams to a scratch file beside it as labelled, then once more into place with the
// final ids (the scratch file is removed however it ends).
BuildingCleanupStatistics writeLabelledCloud(const Scene& scene, Run& run, PointSource& labelled,
                                             const BuildingCleanupOptions& cleanup = {});

// Records the query stage in run.json (how the points from `source_name` were labelled, the ids'
// clean-up, and `extra`) and reports it on stderr. A survey in blocks ends its join with it.
void recordQuery(Run& run, const QueryStatistics& statistics, const BuildingCleanupStatistics& cleanup,
                 const std::string& source_name, const nlohmann::json& extra = nlohmann::json::object());

// For a run without a semantic field (a survey without labels): the same cloud, in ENU with its
// colours, every point unlabelled and without a building, as RUN/points/labelled.ply, so that it
// exports like a labelled one (stage "query" records labels "none"); streamed. Returns the point
// count.
std::uint64_t writeUnlabelledCloud(const Scene& scene, Run& run);

}  // namespace aerial_lift
