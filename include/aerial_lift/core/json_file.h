#pragma once
// Reading JSON files with errors that name the file (nlohmann-json does the parsing).

#include <filesystem>
#include <nlohmann/json.hpp>

namespace aerial_lift {

nlohmann::json readJsonFile(const std::filesystem::path& path);
// Pretty-printed, atomically.
void writeJsonFile(const std::filesystem::path& path, const nlohmann::json& value);

}  // namespace aerial_lift
