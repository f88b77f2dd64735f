#pragma once
// Helpers shared by the test suites: scratch folders, running the aerial_lift executable, and the
// location of ../shared/ test data.

#include <filesystem>
#include <string>
#include <vector>

namespace aerial_lift::testing {

// A fresh folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs a shell command line, capturing stdout and stderr.
CommandResult runCommand(const std::string& command_line);
// Runs the aerial_lift executable built with the tests (AERIAL_LIFT_BIN) with these arguments.
CommandResult runAerialLift(const std::vector<std::string>& arguments);
// Quotes one argument for /bin/sh.
std::string shellQuote(const std::string& argument);
// The synthetic city of the tiny preset for this seed, synthesised once per test process (kept until
// it exits). Tests that change the scene use a seed of their own.
const std::filesystem::path& tinySyntheticScene(int seed);

// ../shared/ relative to the repository root (tests run from the root).
std::filesystem::path sharedDir();
// Number of lines of a text.
int countLines(const std::string& text);
std::string readFile(const std::filesystem::path& path);
// Copies a file a person should look at (a screenshot) to build/test-artefacts/name.
void keepArtefact(const std::filesystem::path& file, const std::string& name);

}  // namespace aerial_lift::testing
