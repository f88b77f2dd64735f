#include "js_check.h"

#include <filesystem>
#include <stdexcept>

#include "test_support.h"

namespace aerial_lift::testing {

nlohmann::json runJsCheck(const std::string& script, const std::vector<std::string>& arguments) {
  const std::filesystem::path folder = std::filesystem::path("tests") / "js";
  if (!std::filesystem::is_directory(folder / "node_modules"))
    throw std::runtime_error("tests/js/node_modules is missing: run `npm ci --prefix tests/js` from the repository root before the tests");
  std::string command = "node " + shellQuote((folder / script).string());
  for (const std::string& argument : arguments) command += " " + shellQuote(argument);
  const CommandResult result = runCommand(command);
  if (result.exit_code != 0)
    throw std::runtime_error(script + " failed (exit " + std::to_string(result.exit_code) + "): " + result.err);
  try {
    return nlohmann::json::parse(result.out);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(script + " printed no valid JSON: " + e.what());
  }
}

}  // namespace aerial_lift::testing
