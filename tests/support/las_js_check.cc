#include "las_js_check.h"

#include <stdexcept>

#include "test_support.h"

namespace aerial_lift::testing {

nlohmann::json runLasJsCheck(const std::string& script, const std::filesystem::path& file,
                             int max_points) {
  const std::filesystem::path folder = std::filesystem::path("tests") / "js";
  if (!std::filesystem::is_directory(folder / "node_modules" / "copc") ||
      !std::filesystem::is_directory(folder / "node_modules" / "@loaders.gl" / "las"))
    throw std::runtime_error(
        "tests/js/node_modules is missing: run `npm ci --prefix tests/js` "
        "from the repository root before the tests");
  const CommandResult result =
      runCommand("node " + shellQuote((folder / script).string()) + " " +
                 shellQuote(file.string()) + " " + std::to_string(max_points));
  if (result.exit_code != 0)
    throw std::runtime_error(script + " failed on " + file.string() + " (exit " +
                             std::to_string(result.exit_code) + "): " + result.err);
  try {
    return nlohmann::json::parse(result.out);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(script + " printed no valid JSON: " + e.what());
  }
}

}  // namespace aerial_lift::testing
