#pragma once
// The building inventory of a run, RUN/buildings/inventory.json: the analyse command writes it from
// the labelled points of query (or of analyse --points), with the official footprints recorded
// with the run where there are any; export reads it, analysing first where it is missing.

#include "aerial_lift/analytics/building_analysis.h"

namespace aerial_lift {
class Run;
struct RunFrame;
}  // namespace aerial_lift

namespace aerial_lift::cli {

// Analyses RUN/points/labelled.ply, writes the inventory and records stage "analyse". Recorded
// footprints replace the points' building ids first (written back, so that every export agrees).
BuildingInventory analyseRun(Run& run, const RunFrame& frame, const BuildingAnalysisOptions& options = {});

// The inventory written by analyse; analysed now (default options) when there is none, when an older
// version wrote it, or when query ran again after it.
BuildingInventory runInventory(Run& run, const RunFrame& frame);

}  // namespace aerial_lift::cli
