#include "aerial_lift/core/json_file.h"

#include <algorithm>
#include <fstream>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"

namespace aerial_lift {

nlohmann::json readJsonFile(const std::filesystem::path& path) {
  requireReadableFile(path);
  std::ifstream stream(path);
  try {
    return nlohmann::json::parse(stream);
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    if (const auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
    throw fileError(path, "invalid JSON: " + what);
  }
}

void writeJsonFile(const std::filesystem::path& path, const nlohmann::json& value) {
  writeTextFileAtomically(path, value.dump(2) + "\n");
}

std::int64_t integerIn(const nlohmann::json& value, std::int64_t min, std::int64_t max,
                       const std::filesystem::path& file, const std::string& what) {
  const bool in_range =
      value.is_number_unsigned()
          ? value.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::max<std::int64_t>(max, 0)) &&
                static_cast<std::int64_t>(value.get<std::uint64_t>()) >= min
          : value.is_number_integer() && value.get<std::int64_t>() >= min && value.get<std::int64_t>() <= max;
  if (!in_range)
    throw fileError(file, what + " must be an integer from " + std::to_string(min) + " to " + std::to_string(max));
  return value.get<std::int64_t>();
}

}  // namespace aerial_lift
