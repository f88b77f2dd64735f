#pragma once
// Writes the building inventory as one self-contained HTML report (inline CSS, JavaScript and SVG,
// nothing fetched from the network) to read in any browser.

#include <filesystem>

#include "aerial_lift/exporters/building_export_context.h"

namespace aerial_lift {

// The page embeds the data as JSON (<script type="application/json" id="inventory-data">) and its
// script draws: summary figures; the run's metrics (context.metrics flattened to dotted keys, when
// not empty); an SVG map of the footprints in the output CRS coloured by height with a legend,
// scale bar and grid north; histograms of height and footprint area; a table of every attribute,
// sorted by clicking any column header. The DOM it builds: one <tr data-building-id="ID"> per
// building in #inventory-table tbody, one <path class="footprint" data-building-id="ID"> per
// building in svg#footprint-map. An empty inventory gives a report that says so.
void writeReport(const std::filesystem::path& path, const BuildingExportContext& context);

}  // namespace aerial_lift
