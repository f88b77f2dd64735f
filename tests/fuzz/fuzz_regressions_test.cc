// What fuzzing found stays fixed: every input that once broke a reader (fuzz/regressions/NAME/,
// the minimised finding of a fuzz run) is now a clean aerial_lift::Error or a good read, and every
// seed of the fuzz corpora (fuzz/seeds/NAME/) is a file its reader reads.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "aerial_lift/core/error.h"
#include "fuzzed_readers.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

std::vector<std::uint8_t> bytesOf(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs `reader` on each file of `folder`; `check` gets the file and the error text ("" when read).
template <typename Check>
std::size_t readEach(const fuzz::FuzzedReader& reader, const std::filesystem::path& folder, Check check) {
  if (!std::filesystem::is_directory(folder)) return 0;
  std::size_t inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const testing::TempDir dir;
    const std::vector<std::uint8_t> bytes = bytesOf(entry.path());
    fuzz::writeInput(reader, dir.path(), bytes.data(), bytes.size());
    std::string error;
    try {
      reader.read(dir.path());
    } catch (const Error& e) {
      error = e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << entry.path() << ": not an aerial_lift::Error: " << e.what();
    }
    check(entry.path(), error);
    ++inputs;
  }
  return inputs;
}

TEST(FuzzRegressions, EveryFindingIsAnErrorNamingItsFileOrARead) {
  std::size_t findings = 0;
  for (const fuzz::FuzzedReader& reader : fuzz::fuzzedReaders())
    findings += readEach(reader, std::filesystem::path("fuzz/regressions") / reader.name,
                         [](const std::filesystem::path& input, const std::string& error) {
                           // One line, naming the file the reader was given (a temporary copy).
                           EXPECT_EQ(error.find('\n'), std::string::npos) << input << ": " << error;
                           if (!error.empty()) {
                             EXPECT_NE(error.find("aerial_lift_test"), std::string::npos) << input << ": " << error;
                           }
                         });
  EXPECT_GE(findings, 4u);
}

TEST(FuzzRegressions, EverySeedReads) {
  std::size_t seeds = 0;
  for (const fuzz::FuzzedReader& reader : fuzz::fuzzedReaders())
    seeds += readEach(reader, std::filesystem::path("fuzz/seeds") / reader.name,
                      [](const std::filesystem::path& seed, const std::string& error) { EXPECT_EQ(error, "") << seed; });
  EXPECT_GE(seeds, 7u);
}

}  // namespace
}  // namespace aerial_lift
