// The libFuzzer entry point of fuzz_NAME: the fuzzed reader NAME (AERIAL_LIFT_FUZZED_READER) on
// each input, written into this process's folder under TMPDIR. Only aerial_lift::Error may leave
// the reader: anything else ends the run as a finding.
#include <cstdlib>

#include <unistd.h>

#include "aerial_lift/core/error.h"
#include "fuzzed_readers.h"

namespace {

std::filesystem::path processFolder() {
  const char* tmp = std::getenv("TMPDIR");
  const std::filesystem::path folder =
      std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / ("aerial_lift_fuzz_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

const aerial_lift::fuzz::FuzzedReader& kReader = aerial_lift::fuzz::fuzzedReader(AERIAL_LIFT_FUZZED_READER);
const std::filesystem::path kFolder = processFolder();

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  aerial_lift::fuzz::writeInput(kReader, kFolder, data, size);
  try {
    kReader.read(kFolder);
  } catch (const aerial_lift::Error&) {
  }
  return 0;
}
