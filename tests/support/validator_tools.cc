#include "validator_tools.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace aerial_lift::testing {

void requireTool(const std::string& tool, const std::string& how_to_install) {
  if (runCommand("command -v " + shellQuote(tool)).exit_code != 0)
    throw std::runtime_error(tool + " is not installed: " + how_to_install +
                             " (scripts/install-deps.sh installs it)");
}

CommandResult ogrinfo(const std::string& arguments) {
  requireTool("ogrinfo", "apt-get install gdal-bin");
  return runCommand("ogrinfo " + arguments);
}

std::string valueAfter(const std::string& text, const std::string& key) {
  std::istringstream lines(text);
  std::string line;
  const std::string prefix = key + ": ";
  while (std::getline(lines, line))
    if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
  return "";
}

CommandResult validateGeoPackage(const std::filesystem::path& file) {
  const std::string python = "/usr/bin/python3";
  requireTool(python, "apt-get install python3-gdal");
  if (runCommand(python + " -c 'import osgeo_utils.samples.validate_gpkg'").exit_code != 0)
    throw std::runtime_error(
        "GDAL's validate_gpkg is missing: apt-get install python3-gdal (scripts/install-deps.sh "
        "installs it)");
  return runCommand(python + " -m osgeo_utils.samples.validate_gpkg " + shellQuote(file.string()));
}

CommandResult validateCityJson(const std::filesystem::path& file) {
  requireTool("node", "apt-get install nodejs npm");
  const std::filesystem::path js = std::filesystem::path("tests") / "js";
  if (!std::filesystem::is_directory(js / "node_modules" / "ajv") ||
      !std::filesystem::is_directory(js / "node_modules" / "ajv-formats"))
    throw std::runtime_error(
        "tests/js/node_modules has no ajv / ajv-formats: run `npm ci --prefix tests/js` from the "
        "repository root before the tests");
  const std::filesystem::path schema = sharedDir() / "schemas" / "cityjson" / "cityjson.min.schema.json";
  if (!std::filesystem::is_regular_file(schema))
    throw std::runtime_error(schema.string() + " is missing (the CityJSON 2.0 schema of shared/)");
  return runCommand("node " + shellQuote((js / "validate_cityjson.mjs").string()) + " " +
                    shellQuote(schema.string()) + " " + shellQuote(file.string()));
}

Eigen::Vector3d cs2csFromWgs84(double lat, double lon, double height, int epsg) {
  requireTool("cs2cs", "apt-get install proj-bin");
  char input[128];
  std::snprintf(input, sizeof input, "%.12f %.12f %.6f", lat, lon, height);
  const CommandResult result = runCommand("printf '%s\\n' " + shellQuote(input) +
                                          " | cs2cs -f %.6f EPSG:4326 EPSG:" + std::to_string(epsg));
  std::istringstream words(result.out);
  Eigen::Vector3d point;
  if (result.exit_code != 0 || !(words >> point.x() >> point.y() >> point.z()))
    throw std::runtime_error("cs2cs failed: " + result.out + result.err);
  return point;
}

std::string folderListing(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string listing;
  for (const auto& name : names) listing += (listing.empty() ? "" : " ") + name;
  return listing;
}

}  // namespace aerial_lift::testing
