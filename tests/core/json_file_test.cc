#include "aerial_lift/core/json_file.h"

#include <gtest/gtest.h>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

std::string errorOf(const nlohmann::json& value, std::int64_t min, std::int64_t max) {
  try {
    integerIn(value, min, max, "cameras.json", "width");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Only JSON integers within the range are integers: a float (even 3.0), a float beyond int's range
// (undefined behaviour through get<int>()), a string, or an integer that get<int>() would wrap.
TEST(IntegerIn, TakesJsonIntegersInItsRangeOnly) {
  EXPECT_EQ(integerIn(nlohmann::json(320), 1, 1000, "cameras.json", "width"), 320);
  EXPECT_EQ(integerIn(nlohmann::json(0u), 0, 5, "cameras.json", "width"), 0);
  EXPECT_EQ(integerIn(nlohmann::json(-4), -5, 5, "cameras.json", "width"), -4);
  const std::string expected = "cameras.json: width must be an integer from 1 to 1000";
  for (const nlohmann::json& bad : {nlohmann::json(3.0), nlohmann::json(3.2e103), nlohmann::json("320"),
                                    nlohmann::json(4294967616LL), nlohmann::json(18446744073709551615ull),
                                    nlohmann::json(0), nlohmann::json(nullptr)})
    EXPECT_EQ(errorOf(bad, 1, 1000), expected) << bad.dump();
}

}  // namespace
}  // namespace aerial_lift
