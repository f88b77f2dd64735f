#pragma once
// Writes the building inventory as CSV (RFC 4180): one row per building with its attributes and
// its footprint as WKT in the output CRS.

#include <filesystem>

#include "aerial_lift/exporters/building_export_context.h"

namespace aerial_lift {

// A header row with the names of buildingAttributes() then "footprint_wkt"; one row per building:
// integers, reals (shortest exact form, always with a decimal point), texts, empty for no value;
// the footprint as a 2-D WKT MULTIPOLYGON in context.crs. Fields with a comma, quote, CR or LF are quoted, quotes doubled;
// lines end with CRLF. An empty inventory gives the header row alone.
void writeCsv(const std::filesystem::path& path, const BuildingExportContext& context);

}  // namespace aerial_lift
