#include "draco_checks.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "test_support.h"

namespace aerial_lift::testing {

void dracoDecodeToPly(const std::filesystem::path& drc, const std::filesystem::path& ply) {
  if (runCommand("command -v draco_decoder").exit_code != 0)
    throw std::runtime_error(
        "draco_decoder is not installed: install the Debian package draco (apt-get install draco)");
  const CommandResult result = runCommand("draco_decoder -i " + shellQuote(drc.string()) + " -o " +
                                          shellQuote(ply.string()));
  if (result.exit_code != 0)
    throw std::runtime_error("draco_decoder failed on " + drc.string() + " (exit " +
                             std::to_string(result.exit_code) + "): " + result.out + result.err);
}

nlohmann::json dracoJsCheck(const std::filesystem::path& drc) {
  const std::filesystem::path folder = std::filesystem::path("tests") / "js";
  if (!std::filesystem::is_directory(folder / "node_modules" / "draco3d"))
    throw std::runtime_error(
        "tests/js/node_modules/draco3d is missing: run `npm ci --prefix tests/js` from the "
        "repository root before the tests (npm package draco3d)");
  const CommandResult result = runCommand(
      "node " + shellQuote((folder / "check_draco.mjs").string()) + " " + shellQuote(drc.string()));
  if (result.exit_code != 0)
    throw std::runtime_error("check_draco.mjs failed on " + drc.string() + " (exit " +
                             std::to_string(result.exit_code) + "): " + result.err);
  try {
    return nlohmann::json::parse(result.out);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("check_draco.mjs printed no valid JSON: ") + e.what());
  }
}

nlohmann::json dracoAttribute(const nlohmann::json& decoded, const std::string& type,
                              const std::string& name) {
  for (const nlohmann::json& attribute : decoded["attributes"]) {
    if (attribute["type"] != type) continue;
    const nlohmann::json& metadata = attribute["metadata"];
    if (name.empty() || (metadata.contains("name") && metadata["name"]["string"] == name))
      return attribute;
  }
  ADD_FAILURE() << "no " << type << " attribute named \"" << name << "\"";
  return nlohmann::json::object();
}

}  // namespace aerial_lift::testing
