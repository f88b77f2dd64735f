#include "aerial_lift/ingest/las_class_map.h"

#include <gtest/gtest.h>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

TEST(LasClassMap, DefaultsFollowTheClassTable) {
  const ClassTable table = ClassTable::defaults();
  const LasClassMap map = LasClassMap::fromTable(table);
  EXPECT_EQ(map.classOf(6), table.building());
  EXPECT_EQ(map.classOf(2), table.ground());
  for (std::uint8_t vegetation : {3, 4, 5}) EXPECT_EQ(map.classOf(vegetation), table.tree()) << int(vegetation);
  EXPECT_EQ(map.classOf(64), table.car());  // the table's user-defined car code
  for (std::uint8_t other : {0, 1, 7, 9, 17, 26, 255}) EXPECT_EQ(map.classOf(other), table.unlabelled()) << int(other);
}

TEST(LasClassMap, OverridesMapOtherSchemes) {
  const ClassTable table = ClassTable::defaults();
  const LasClassMap map = LasClassMap::fromTable(table, " 9=ground, 26 = building,6=unlabelled,");
  EXPECT_EQ(map.classOf(9), table.ground());
  EXPECT_EQ(map.classOf(26), table.building());
  EXPECT_EQ(map.classOf(6), table.unlabelled());
  EXPECT_EQ(map.classOf(2), table.ground());
}

TEST(LasClassMap, BadEntriesAreOneLineErrors) {
  const ClassTable table = ClassTable::defaults();
  for (const auto& [overrides, problem] : std::vector<std::pair<std::string, std::string>>{
           {"9", "expected LAS code (0-255) = class name"},
           {"256=ground", "expected LAS code"},
           {"x=ground", "expected LAS code"},
           {"9=water", "no class \"water\" (classes: unlabelled, building, ground, car, tree)"}}) {
    try {
      LasClassMap::fromTable(table, overrides);
      ADD_FAILURE() << overrides << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace aerial_lift
