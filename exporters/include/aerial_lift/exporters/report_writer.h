#pragma once
// Writes the building inventory as one self-contained HTML report (inline CSS, JavaScript and SVG,
// nothing fetched from the network) to read in any browser.

#include <filesystem>

#include "aerial_lift/exporters/building_export_context.h"

namespace aerial_lift {

// The page embeds the data as JSON (<script type="application/json" id="inventory-data">) and its
// script draws: summary figures with the buildings per quality grade; the run's evaluation
// (context.metrics, eval.json's layout) as tables — semantic IoU per class for raw, fused, field
// and 3-D labels, PQ with SQ/RQ/TP/FP/FN, the inventory against the true buildings — and every
// other figure in a folded list; an SVG map of the footprints and the survey area in the output
// CRS coloured by height or quality (a toggle) with a legend, scale bar and grid north; histograms
// of height and footprint area; a table of every attribute, sorted by clicking any column header,
// each id linking to meshes/building_ID.obj where that file exists beside the report. The DOM it
// builds: one <tr data-building-id="ID"> per building in #inventory-table tbody, one
// <path class="footprint" data-building-id="ID"> per building in svg#footprint-map, and
// body[data-metrics-overflow]: the evaluation cells whose text overruns their box (0 when none
// does). An empty inventory gives a report that says so.
void writeReport(const std::filesystem::path& path, const BuildingExportContext& context);

}  // namespace aerial_lift
