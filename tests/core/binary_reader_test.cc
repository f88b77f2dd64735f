#include "aerial_lift/core/binary_reader.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_support.h"

namespace aerial_lift {
namespace {

TEST(BinaryReader, ReadsLittleEndianValuesAndReportsTruncation) {
  testing::TempDir dir;
  const auto path = dir / "data.bin";
  {
    std::ofstream out(path, std::ios::binary);
    const std::uint32_t value = 0x01020304u;
    out.write(reinterpret_cast<const char*>(&value), 4);
    out.write("name\0", 5);
    out.write("\x01\x02", 2);
  }
  BinaryReader reader(path);
  EXPECT_EQ(reader.read<std::uint32_t>("value"), 0x01020304u);
  EXPECT_EQ(reader.readCString("name"), "name");
  EXPECT_EQ(reader.remaining(), 2u);
  try {
    reader.read<std::uint32_t>("camera id");
    FAIL();
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("data.bin: truncated at byte 9 (reading camera id)"), std::string::npos)
        << message;
  }
}

TEST(BinaryReader, MissingFileIsNamed) {
  try {
    BinaryReader reader("/nonexistent/file.bin");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/file.bin: not found");
  }
}

}  // namespace
}  // namespace aerial_lift
