#pragma once
// The stages of a whole-chain command (demo, process) run once each and timed; a stage whose work
// is already in the folders is skipped and said so, and the times are printed as a table.

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace aerial_lift::cli {

class StageClock {
 public:
  // `command` names the reporter of the skip messages ("demo", "process").
  explicit StageClock(std::string command) : command_(std::move(command)) {}
  void run(const std::string& name, bool done, const std::function<void()>& work);
  void print() const;

 private:
  std::string command_;
  std::vector<std::pair<std::string, double>> rows_;
};

}  // namespace aerial_lift::cli
