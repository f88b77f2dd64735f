#include "self_path.h"

#include <filesystem>

namespace aerial_lift::cli {

std::string selfExecutable() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("aerial_lift") : path.string();
}

}  // namespace aerial_lift::cli
