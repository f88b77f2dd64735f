#pragma once
// Which images train the fields and which are held out for evaluation: split.json
// ({"train": [...], "test": [...]} image names) or, by default, every 8th image (sorted by name,
// starting with the first) as a test view.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace aerial_lift {

struct Split {
  std::set<std::string> train;
  std::set<std::string> test;

  bool isTest(const std::string& name) const { return test.count(name) > 0; }
  bool isTrain(const std::string& name) const { return train.count(name) > 0; }

  static Split everyEighth(const std::vector<std::string>& sorted_names);
  // Names not in the model are an error naming the file.
  static Split fromJsonFile(const std::filesystem::path& path, const std::vector<std::string>& names);
};

}  // namespace aerial_lift
