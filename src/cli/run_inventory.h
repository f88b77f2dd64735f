#pragma once
// The building inventory of a run, RUN/buildings/inventory.json: the analyse command writes it from
// the labelled points of query; export reads it, analysing first where it is missing.

#include "aerial_lift/analytics/building_analysis.h"

namespace aerial_lift {
class Run;
class Scene;
}  // namespace aerial_lift

namespace aerial_lift::cli {

// Analyses RUN/points/labelled.ply, writes the inventory and records stage "analyse".
BuildingInventory analyseRun(Run& run, const Scene& scene, const BuildingAnalysisOptions& options = {});

// The inventory written by analyse; analysed now (default options) when there is none or query
// ran again after it.
BuildingInventory runInventory(Run& run, const Scene& scene);

}  // namespace aerial_lift::cli
