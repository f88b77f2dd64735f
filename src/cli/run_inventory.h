#pragma once
// The building inventory of a run, RUN/buildings/inventory.json: the analyse command writes it from
// the labelled points of query (or of analyse --points), with the official footprints recorded
// with the run where there are any; export reads it, analysing first where it is missing.

#include "aerial_lift/analytics/building_analysis.h"
#include "aerial_lift/lift/run_survey_edge.h"

namespace aerial_lift {
class Run;
struct RunFrame;
}  // namespace aerial_lift

namespace aerial_lift::cli {

// Analyses RUN/points/labelled.ply, writes the inventory and records stage "analyse". Recorded
// footprints replace the points' building ids first (written back, so that every export agrees).
// The buildings are graded with the survey's figures, and those outside the survey area kept as
// `survey.within` says.
BuildingInventory analyseRun(Run& run, const RunFrame& frame, const BuildingAnalysisOptions& options = {},
                             const SurveyEdgeRequest& survey = {});

// The inventory written by analyse; analysed now (default options, the survey area and --within of
// the last analyse) when there is none, when an older version wrote it, or when query ran again
// after it.
BuildingInventory runInventory(Run& run, const RunFrame& frame);

}  // namespace aerial_lift::cli
