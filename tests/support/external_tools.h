#pragma once
// Runs the PROJ and GDAL command-line tools (cs2cs, cct, proj, gdalsrsinfo) that check the geo
// library independently; a missing tool fails the test with the Debian package to install.

#include <string>
#include <vector>

namespace aerial_lift::testing {

// `tool arguments` with `input` on stdin; returns stdout. Throws std::runtime_error (a test
// failure) when the tool is not installed or exits with an error.
std::string runTool(const std::string& tool, const std::string& debian_package,
                    const std::string& arguments, const std::string& input = "");

// Every whitespace-separated number of a text, in order (other words are skipped).
std::vector<double> numbersIn(const std::string& text);

// WKT with the whitespace outside quoted names removed (gdalsrsinfo prints it over many lines).
std::string compactWkt(const std::string& wkt);

}  // namespace aerial_lift::testing
