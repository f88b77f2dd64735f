#pragma once
// Header comments of PLY and OBJ end at the line break: text put in one has its breaks turned into
// spaces.

#include <algorithm>
#include <string>

namespace aerial_lift {

inline std::string singleLine(std::string text) {
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return text;
}

}  // namespace aerial_lift
