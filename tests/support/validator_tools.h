#pragma once
// Runs the independent validators the building exporters' tests check files with (GDAL's ogrinfo
// and validate_gpkg, node + ajv, PostgreSQL, Chromium); a missing one fails the test with what to
// install, it never skips it.

#include <Eigen/Core>
#include <filesystem>
#include <string>

#include "test_support.h"

namespace aerial_lift::testing {

// Throws std::runtime_error "<tool> is not installed: install ..." unless `tool` (a command name
// or an absolute path) can be run.
void requireTool(const std::string& tool, const std::string& how_to_install);

// `ogrinfo arguments`, requiring gdal-bin; returns the result (exit code, stdout, stderr).
CommandResult ogrinfo(const std::string& arguments);

// The value printed after "<key>: " on the first line that starts with it (ogrinfo -so output).
std::string valueAfter(const std::string& text, const std::string& key);

// GDAL's GeoPackage validator (Debian python3-gdal, run with /usr/bin/python3).
CommandResult validateGeoPackage(const std::filesystem::path& file);

// tests/js/validate_cityjson.mjs with ../shared/schemas/cityjson/cityjson.min.schema.json;
// requires node and tests/js/node_modules (npm ci --prefix tests/js).
CommandResult validateCityJson(const std::filesystem::path& file);

// PROJ's cs2cs (proj-bin): WGS 84 lat, lon, ellipsoidal height to EPSG:<epsg> (easting, northing,
// height).
Eigen::Vector3d cs2csFromWgs84(double lat, double lon, double height, int epsg);

// Names of the entries of a folder, sorted.
std::string folderListing(const std::filesystem::path& folder);

}  // namespace aerial_lift::testing
