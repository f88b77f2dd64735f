#include "las_js_check.h"

#include <stdexcept>

#include "js_check.h"

namespace aerial_lift::testing {

nlohmann::json runLasJsCheck(const std::string& script, const std::filesystem::path& file,
                             int max_points) {
  const std::filesystem::path modules = std::filesystem::path("tests") / "js" / "node_modules";
  if (!std::filesystem::is_directory(modules / "copc") || !std::filesystem::is_directory(modules / "@loaders.gl" / "las"))
    throw std::runtime_error(
        "tests/js/node_modules is missing: run `npm ci --prefix tests/js` "
        "from the repository root before the tests");
  return runJsCheck(script, {file.string(), std::to_string(max_points)});
}

}  // namespace aerial_lift::testing
