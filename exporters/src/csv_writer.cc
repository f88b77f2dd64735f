#include "aerial_lift/exporters/csv_writer.h"

#include <cstdio>
#include <cstdlib>
#include <variant>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/exporters/ogr_building_geometry.h"
#include "aerial_lift/exporters/projected_building.h"

namespace aerial_lift {
namespace {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string formatValue(const AttributeValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return "";
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          return std::to_string(v);
        } else if constexpr (std::is_same_v<T, double>) {
          // The shortest of 15 to 17 significant digits that reads back as the same double.
          char text[32];
          for (int precision = 15; precision <= 17; ++precision) {
            std::snprintf(text, sizeof text, "%.*g", precision, v);
            if (std::strtod(text, nullptr) == v) break;
          }
          // "12.0", not "12": readers that guess column types (GDAL, QGIS) see a real.
          const std::string number = text;
          return number.find_first_of(".einf") == std::string::npos ? number + ".0" : number;
        } else {
          return v;
        }
      },
      value);
}

}  // namespace

void writeCsv(const std::filesystem::path& path, const BuildingExportContext& context) {
  const std::vector<ProjectedBuilding> buildings = projectBuildings(context, path.string());
  std::string text;
  for (const BuildingAttribute& attribute : buildingAttributes()) text += attribute.name + ",";
  text += "footprint_wkt\r\n";
  for (const ProjectedBuilding& building : buildings) {
    for (const AttributeValue& value : building.attributes) text += csvField(formatValue(value)) + ",";
    text += csvField(isoWkt(*footprintGeometry(building, false))) + "\r\n";
  }
  writeTextFileAtomically(path, text);
}

}  // namespace aerial_lift
