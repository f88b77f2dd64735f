#pragma once
// Which class of the class table each ASPRS LAS classification code of an outside cloud stands
// for: by default every class takes its own LAS code (building 6, ground 2, tree 5), codes 3 and 4
// (low and medium vegetation) go to the tree class too, and every other code (1 unclassified,
// 9 water, 26 bridge, ...) is kept as unlabelled. Overrides serve other schemes.

#include <array>
#include <cstdint>
#include <string>

#include "aerial_lift/scene/class_table.h"

namespace aerial_lift {

class LasClassMap {
 public:
  // `overrides`: "code=class,..." with class names of the table, e.g. "9=ground,26=ground,17=building"
  // ("unlabelled" drops a code). Error naming the entry for a bad code or an unknown class.
  static LasClassMap fromTable(const ClassTable& table, const std::string& overrides = "");

  std::uint8_t classOf(std::uint8_t las_code) const { return ids_[las_code]; }

 private:
  std::array<std::uint8_t, 256> ids_{};
};

}  // namespace aerial_lift
