#pragma once
// Runs an independent LAS reader of tests/js (npm copc, @loaders.gl/las) on a file and returns the
// JSON it prints, for the tests that compare our LAS reader and writer with it.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace aerial_lift::testing {

// `script` is "check_las_copc.mjs" or "check_las_loaders.mjs"; it reports the values of the first
// `max_points` points. Throws std::runtime_error, failing the test, when tests/js/node_modules is
// missing (the message says to run `npm ci --prefix tests/js`) or the script fails.
nlohmann::json runLasJsCheck(const std::string& script, const std::filesystem::path& file,
                             int max_points);

}  // namespace aerial_lift::testing
