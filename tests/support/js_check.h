#pragma once
// Runs one of the independent checks of tests/js (node scripts over npm readers and validators)
// and returns the JSON it prints.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace aerial_lift::testing {

// `node tests/js/<script> arguments...`. Throws std::runtime_error, failing the test, when
// tests/js/node_modules is missing (the message says to run `npm ci --prefix tests/js`), the
// script fails or prints no JSON.
nlohmann::json runJsCheck(const std::string& script, const std::vector<std::string>& arguments);

}  // namespace aerial_lift::testing
