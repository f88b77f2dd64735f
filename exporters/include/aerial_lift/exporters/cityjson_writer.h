#pragma once
// Writes the building inventory as CityJSON 2.0 (https://www.cityjson.org/specs/2.0.1/): one
// Building per building with its attributes, an LoD 1.2 Solid and an LoD 2.2 Solid where found.

#include <filesystem>

#include "aerial_lift/exporters/building_export_context.h"

namespace aerial_lift {

// Vertices are integers under `transform` (scale 0.001, translate the data's minimum rounded down
// to the metre), shared between the solids, in the output CRS (which must be projected or local
// ENU; metadata.referenceSystem is its OGC URL, absent for local ENU). City object ids are
// "building_<id>"; each solid is a shell of triangles with semantics GroundSurface, WallSurface,
// RoofSurface per triangle. An empty inventory gives a valid file without city objects.
void writeCityJson(const std::filesystem::path& path, const BuildingExportContext& context);

}  // namespace aerial_lift
