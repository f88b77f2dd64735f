#pragma once
// The web viewer of a run (viewer_writer.h), shared by `export --format viewer` and `view`: the
// labelled cloud, the inventory (analysed first where it is missing), the survey's cameras where
// the run has a scene, and the raw labels of the points where the scene has semantic labels.

#include <filesystem>

#include "aerial_lift/exporters/viewer_writer.h"
#include "aerial_lift/geo/crs.h"

namespace aerial_lift {
class Run;
struct RunFrame;
}  // namespace aerial_lift

namespace aerial_lift::cli {

// Error naming RUN/points/labelled.ply when query has not run.
ViewerSummary writeRunViewer(Run& run, const RunFrame& frame, const std::filesystem::path& folder, const Crs& crs);

}  // namespace aerial_lift::cli
