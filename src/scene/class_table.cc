#include "aerial_lift/scene/class_table.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"

namespace aerial_lift {

ClassTable ClassTable::defaults() {
  ClassTable table;
  table.classes_ = {{0, "unlabelled", 1, {0, 0, 0}},
                    {1, "building", 6, {128, 0, 0}},
                    {2, "ground", 2, {192, 192, 192}},
                    {3, "car", 64, {192, 0, 192}},
                    {4, "tree", 5, {0, 128, 0}}};
  table.indexRoles();
  return table;
}

ClassTable ClassTable::fromJsonFile(const std::filesystem::path& path) {
  return fromJson(readJsonFile(path), path.string());
}

ClassTable ClassTable::fromJson(const nlohmann::json& json, const std::string& source) {
  auto fail = [&](const std::string& problem) { return Error(source + ": " + problem); };
  if (!json.is_object() || !json.contains("classes") || !json["classes"].is_array())
    throw fail("expected an object with a \"classes\" array");
  ClassTable table;
  const auto& entries = json["classes"];
  table.classes_.resize(entries.size());
  std::vector<bool> seen(entries.size(), false);
  for (const auto& entry : entries) {
    if (!entry.is_object() || !entry.contains("id") || !entry.contains("name") || !entry["name"].is_string())
      throw fail("every class needs an \"id\" and a string \"name\"");
    const std::int64_t largest_id = std::min<std::int64_t>(static_cast<std::int64_t>(entries.size()) - 1, 255);
    const int id = static_cast<int>(integerIn(entry["id"], 0, largest_id, source, "class id"));
    if (seen[id]) throw fail("class id " + std::to_string(id) + " appears twice");
    seen[id] = true;
    ClassInfo info;
    info.id = id;
    info.name = entry["name"].get<std::string>();
    if (entry.contains("las_class"))
      info.las_code = static_cast<int>(integerIn(entry["las_class"], 0, 255, source, "las_class of \"" + info.name + "\""));
    if (entry.contains("color")) {
      const auto& c = entry["color"];
      if (!c.is_array() || c.size() != 3) throw fail("color of \"" + info.name + "\" must be [r,g,b], each 0..255");
      for (int k = 0; k < 3; ++k)
        info.color[k] = static_cast<std::uint8_t>(integerIn(c[k], 0, 255, source, "color of \"" + info.name + "\""));
    }
    table.classes_[id] = info;
  }
  if (table.classes_.empty()) throw fail("the class table is empty");
  table.indexRoles();
  return table;
}

nlohmann::json ClassTable::toJson() const {
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& c : classes_)
    entries.push_back({{"id", c.id},
                       {"name", c.name},
                       {"las_class", c.las_code},
                       {"color", {c.color[0], c.color[1], c.color[2]}}});
  return {{"classes", entries}};
}

const ClassInfo& ClassTable::info(int id) const {
  if (!contains(id)) throw Error("class id " + std::to_string(id) + " is not in the class table");
  return classes_[id];
}

std::optional<int> ClassTable::find(const std::string& name) const {
  for (const auto& c : classes_)
    if (c.name == name) return c.id;
  return std::nullopt;
}

void ClassTable::indexRoles() {
  building_ = find("building").value_or(-1);
  ground_ = find("ground").value_or(find("road").value_or(-1));
  car_ = find("car").value_or(-1);
  tree_ = find("tree").value_or(-1);
}

}  // namespace aerial_lift
