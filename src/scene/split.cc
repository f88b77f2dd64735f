#include "aerial_lift/scene/split.h"

#include <nlohmann/json.hpp>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"

namespace aerial_lift {

Split Split::everyEighth(const std::vector<std::string>& sorted_names) {
  Split split;
  for (std::size_t i = 0; i < sorted_names.size(); ++i)
    (i % 8 == 0 ? split.test : split.train).insert(sorted_names[i]);
  return split;
}

Split Split::fromJsonFile(const std::filesystem::path& path, const std::vector<std::string>& names) {
  const nlohmann::json json = readJsonFile(path);
  const std::set<std::string> known(names.begin(), names.end());
  Split split;
  for (const char* key : {"train", "test"}) {
    if (!json.is_object() || !json.contains(key) || !json[key].is_array())
      throw fileError(path, std::string("expected a \"") + key + "\" list of image names");
    auto& into = std::string(key) == "train" ? split.train : split.test;
    for (const auto& entry : json[key]) {
      if (!entry.is_string()) throw fileError(path, std::string("\"") + key + "\" must hold strings");
      const auto name = entry.get<std::string>();
      if (!known.count(name))
        throw fileError(path, "image \"" + name + "\" is not a registered image of the model");
      into.insert(name);
    }
  }
  for (const auto& name : split.test)
    if (split.train.count(name)) throw fileError(path, "image \"" + name + "\" is in both train and test");
  return split;
}

}  // namespace aerial_lift
