#include "test_support.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>

namespace aerial_lift::testing {
namespace fs = std::filesystem;

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  std::random_device rd;
  path_ = fs::temp_directory_path() /
          ("aerial_lift_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + "_" +
           std::to_string(rd() % 100000));
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string readFile(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

CommandResult runCommand(const std::string& command_line) {
  TempDir capture;
  const fs::path out = capture / "stdout", err = capture / "stderr";
  const std::string full = "(" + command_line + ") >" + shellQuote(out.string()) + " 2>" +
                           shellQuote(err.string()) + " </dev/null";
  const int status = std::system(full.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = readFile(out);
  result.err = readFile(err);
  return result;
}

std::string shellQuote(const std::string& argument) {
  std::string quoted = "'";
  for (char c : argument) {
    if (c == '\'')
      quoted += "'\\''";
    else
      quoted += c;
  }
  return quoted + "'";
}

CommandResult runAerialLift(const std::vector<std::string>& arguments) {
  const char* binary = std::getenv("AERIAL_LIFT_BIN");
  if (!binary) {
    ADD_FAILURE() << "AERIAL_LIFT_BIN is not set (run the tests through ctest)";
    return {};
  }
  std::string line = shellQuote(binary);
  for (const auto& a : arguments) line += " " + shellQuote(a);
  return runCommand(line);
}

fs::path sharedDir() { return fs::path("..") / "shared"; }

int countLines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  if (!text.empty() && text.back() != '\n') ++lines;
  return lines;
}

const std::filesystem::path& tinySyntheticScene(int seed) {
  static std::map<int, std::pair<std::unique_ptr<TempDir>, std::filesystem::path>> scenes;
  auto& [dir, path] = scenes[seed];
  if (!dir) {
    dir = std::make_unique<TempDir>();
    path = *dir / "tiny";
    const auto result = runAerialLift({"--quiet", "synth", "--preset", "tiny", "--seed", std::to_string(seed), "--out", path.string()});
    EXPECT_EQ(result.exit_code, 0) << result.err;
  }
  return path;
}

}  // namespace aerial_lift::testing

namespace aerial_lift::testing {

void keepArtefact(const std::filesystem::path& file, const std::string& name) {
  const std::filesystem::path folder = AERIAL_LIFT_TEST_ARTEFACTS;
  std::filesystem::create_directories(folder);
  std::filesystem::copy_file(file, folder / name, std::filesystem::copy_options::overwrite_existing);
}

}  // namespace aerial_lift::testing
