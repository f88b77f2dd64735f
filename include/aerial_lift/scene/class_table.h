#pragma once
// The semantic classes of a scene (DESIGN.md §3): id, name, LAS classification code and display
// colour. Pipeline stages find the classes they reason about (building, ground, car, tree) by name.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace aerial_lift {

struct ClassInfo {
  int id = 0;
  std::string name;
  int las_code = 1;
  std::array<std::uint8_t, 3> color{0, 0, 0};
};

class ClassTable {
 public:
  // The paper's table: 0 unlabelled, 1 building, 2 ground, 3 car, 4 tree.
  static ClassTable defaults();
  // classes.json: {"classes": [{"id": 0, "name": "unlabelled", "las_class": 1, "color": [0,0,0]}, ...]}
  static ClassTable fromJsonFile(const std::filesystem::path& path);
  static ClassTable fromJson(const nlohmann::json& json, const std::string& source);
  nlohmann::json toJson() const;

  const std::vector<ClassInfo>& classes() const { return classes_; }
  // Largest id + 1 (ids are dense from 0).
  int count() const { return static_cast<int>(classes_.size()); }
  const ClassInfo& info(int id) const;
  bool contains(int id) const { return id >= 0 && id < count(); }
  // Id of the class with this name, if any.
  std::optional<int> find(const std::string& name) const;
  // Ids of the classes the pipeline needs; -1 when the table has no such class.
  int unlabelled() const { return 0; }
  int building() const { return building_; }
  int ground() const { return ground_; }
  int car() const { return car_; }
  int tree() const { return tree_; }

 private:
  void indexRoles();
  std::vector<ClassInfo> classes_;
  int building_ = -1, ground_ = -1, car_ = -1, tree_ = -1;
};

}  // namespace aerial_lift
