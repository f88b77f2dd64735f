#include "self_path.h"

#include <filesystem>

#include "aerial_lift/core/error.h"

namespace aerial_lift::cli {

std::string selfExecutable() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("aerial_lift") : path.string();
}

std::string syntheticSegmenter(const std::string& scene) {
  if (!std::filesystem::exists(std::filesystem::path(scene) / "gt" / "city.json"))
    throw Error("--segmenter is required for a real scene (see the segmenter protocol in the README)");
  return "'" + selfExecutable() + "' --quiet synth-segment --scene '" + std::filesystem::absolute(scene).string() +
         "' {in} {out}";
}

}  // namespace aerial_lift::cli
