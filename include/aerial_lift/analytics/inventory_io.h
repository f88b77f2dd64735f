#pragma once
// The building inventory as JSON (the analysis stage's output in a run folder, read back by the
// exporters): every field of Building, footprints as arrays of rings of [x, y], meshes as vertex,
// triangle and surface arrays, ENU metres. Reading checks every field, count and index and says
// which building and field is wrong.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "aerial_lift/analytics/building.h"

namespace aerial_lift {

// {"type": "aerial_lift building inventory", "version": 3, "frame": "ENU metres", "buildings": [...],
//  "skipped_footprints": [{"footprint_id", "points", "reason"}, ...],
//  "survey": {"area": [polygon, ...], "source", "within", "left_out"}}; each building with its
//  "quality" (building.h: NaN and absent figures as null)
nlohmann::json inventoryToJson(const BuildingInventory& inventory);
BuildingInventory inventoryFromJson(const nlohmann::json& json, const std::string& source_for_errors);

// Written atomically.
void writeInventory(const std::filesystem::path& path, const BuildingInventory& inventory);
// Whether the file is an inventory of the version this build writes (an older one is to be redone).
bool isCurrentInventory(const std::filesystem::path& path);
BuildingInventory readInventory(const std::filesystem::path& path);

}  // namespace aerial_lift
