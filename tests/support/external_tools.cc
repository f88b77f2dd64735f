#include "external_tools.h"

#include <cctype>
#include <sstream>
#include <stdexcept>

#include "test_support.h"

namespace aerial_lift::testing {

std::string runTool(const std::string& tool, const std::string& debian_package,
                    const std::string& arguments, const std::string& input) {
  if (runCommand("command -v " + tool).exit_code != 0)
    throw std::runtime_error(tool + " is not installed: install the Debian package " +
                             debian_package + " (apt-get install " + debian_package + ")");
  const CommandResult result =
      runCommand("printf '%s' " + shellQuote(input) + " | " + tool + " " + arguments);
  if (result.exit_code != 0)
    throw std::runtime_error(tool + " " + arguments + " failed (exit " +
                             std::to_string(result.exit_code) + "): " + result.err);
  return result.out;
}

std::vector<double> numbersIn(const std::string& text) {
  std::istringstream words(text);
  std::vector<double> numbers;
  std::string word;
  while (words >> word) {
    std::size_t used = 0;
    try {
      const double value = std::stod(word, &used);
      if (used == word.size()) numbers.push_back(value);
    } catch (const std::logic_error&) {
    }
  }
  return numbers;
}

std::string compactWkt(const std::string& wkt) {
  std::string compact;
  bool quoted = false;
  for (char c : wkt) {
    if (c == '"') quoted = !quoted;
    if (quoted || !std::isspace(static_cast<unsigned char>(c))) compact += c;
  }
  return compact;
}

}  // namespace aerial_lift::testing
