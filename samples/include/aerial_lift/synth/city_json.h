#pragma once
// gt/city.json: the complete description of a synthetic city (seed, preset, terrain, streets,
// buildings, trees, cars), written by `synth` and read back by `synth-segment` to rebuild the
// meshes exactly. Reading validates every field; errors name the file and the field.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "aerial_lift/synth/city.h"

namespace aerial_lift {

// The "generator" value that marks a folder as a previous synth output.
inline constexpr const char* kSynthGeneratorName = "aerial_lift synth";

nlohmann::json cityToJson(const City& city);
City cityFromJson(const nlohmann::json& json, const std::string& source_for_errors);

void writeCityJson(const std::filesystem::path& path, const City& city);
City readCityJson(const std::filesystem::path& path);

}  // namespace aerial_lift
