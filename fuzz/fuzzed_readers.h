#pragma once
// Every reader of outside data that the fuzz targets exercise, by name: the files it reads (one,
// or the several of a folder) and what it does with them. The fuzz targets (fuzz_target.cc) feed
// it mutated bytes; the regression test (tests/fuzz) feeds it the inputs fuzzing once broke it
// with (fuzz/regressions/NAME/) and the seeds (fuzz/seeds/NAME/). An aerial_lift::Error is the
// expected answer to a bad file; anything else — another exception, a crash, a sanitizer report, a
// hang, an allocation over libFuzzer's limit — is a bug.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace aerial_lift::fuzz {

struct FuzzedReader {
  std::string name;                                         // fuzz_NAME, fuzz/seeds/NAME
  std::vector<std::string> files;                           // the files an input becomes, in a folder
  std::function<void(const std::filesystem::path&)> read;  // reads them from that folder
};

const std::vector<FuzzedReader>& fuzzedReaders();
// Error naming the reader when there is none of that name.
const FuzzedReader& fuzzedReader(const std::string& name);

// An input of a reader of several files holds them joined by this line (scripts/fuzz.sh makes the
// seeds so); a missing part is an empty file.
inline constexpr char kFileSeparator[] = "\n#aerial_lift-fuzz-next-file#\n";

// Writes `input` into `folder` as the reader's files.
void writeInput(const FuzzedReader& reader, const std::filesystem::path& folder, const std::uint8_t* data, std::size_t size);

}  // namespace aerial_lift::fuzz
