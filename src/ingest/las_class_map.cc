#include "aerial_lift/ingest/las_class_map.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

constexpr std::uint8_t kLowVegetation = 3, kMediumVegetation = 4;

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  return first == std::string::npos ? "" : text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

}  // namespace

LasClassMap LasClassMap::fromTable(const ClassTable& table, const std::string& overrides) {
  LasClassMap map;
  map.ids_.fill(static_cast<std::uint8_t>(table.unlabelled()));
  for (const ClassInfo& info : table.classes())
    if (info.id != table.unlabelled() && info.las_code >= 0 && info.las_code < 256)
      map.ids_[info.las_code] = static_cast<std::uint8_t>(info.id);
  if (table.tree() >= 0)
    for (std::uint8_t code : {kLowVegetation, kMediumVegetation})
      if (map.ids_[code] == table.unlabelled()) map.ids_[code] = static_cast<std::uint8_t>(table.tree());

  std::istringstream entries(overrides);
  for (std::string entry; std::getline(entries, entry, ',');) {
    entry = trimmed(entry);
    if (entry.empty()) continue;
    const std::size_t equals = entry.find('=');
    const std::string code = equals == std::string::npos ? "" : trimmed(entry.substr(0, equals));
    const std::string name = equals == std::string::npos ? "" : trimmed(entry.substr(equals + 1));
    if (code.empty() || code.size() > 3 || !std::all_of(code.begin(), code.end(), [](unsigned char c) { return std::isdigit(c); }) ||
        std::stoi(code) > 255)
      throw Error("class map entry \"" + entry + "\": expected LAS code (0-255) = class name, e.g. 9=ground");
    const auto id = table.find(name);
    if (!id) {
      std::string known;
      for (const ClassInfo& info : table.classes()) known += (known.empty() ? "" : ", ") + info.name;
      throw Error("class map entry \"" + entry + "\": no class \"" + name + "\" (classes: " + known + ")");
    }
    map.ids_[std::stoi(code)] = static_cast<std::uint8_t>(*id);
  }
  return map;
}

}  // namespace aerial_lift
