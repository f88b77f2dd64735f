#pragma once
// Reading JSON files with errors that name the file (nlohmann-json does the parsing).

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace aerial_lift {

nlohmann::json readJsonFile(const std::filesystem::path& path);
// Pretty-printed, atomically.
void writeJsonFile(const std::filesystem::path& path, const nlohmann::json& value);

// `value` of `file` as an integer from `min` to `max`, or the Error "FILE: WHAT must be an integer
// from MIN to MAX". Only JSON integers are: 3.0, 1e100 or "3" are not (nlohmann's get<int>() would
// convert a float out of int's range, which is undefined behaviour, and wrap a large integer).
std::int64_t integerIn(const nlohmann::json& value, std::int64_t min, std::int64_t max,
                       const std::filesystem::path& file, const std::string& what);

}  // namespace aerial_lift
