#include "aerial_lift/core/json_file.h"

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

}  // namespace aerial_lift
