#pragma once
// The tiny synthetic scene (seed 1) shared by the synth tests: generated once per test process.

#include <filesystem>

#include "aerial_lift/synth/city.h"

namespace aerial_lift::testing {

inline constexpr std::uint64_t kTinySeed = 1;

const std::filesystem::path& tinyScene();
// The city of tinyScene(), read back from its gt/city.json.
const City& tinyCity();

}  // namespace aerial_lift::testing
