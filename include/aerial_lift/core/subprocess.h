#pragma once
// Running outside programs (COLMAP, a user's segmenter) through /bin/sh: quoting, the exit status
// in words, and the output read line by line as it comes (for progress and logs).

#include <functional>
#include <string>

namespace aerial_lift {

// One argument quoted for /bin/sh.
std::string shellQuote(const std::string& argument);

struct CommandOutcome {
  bool succeeded = false;
  std::string status;  // "exit code 3", "killed by signal 9", "could not be started"
};

// Runs `command_line` with its stdout and stderr joined, calling `on_line` with every line (without
// the newline) as it arrives; returns when the command ends.
CommandOutcome runCommandLines(const std::string& command_line, const std::function<void(const std::string&)>& on_line);
// Runs `command_line` with its output going where ours goes.
CommandOutcome runCommand(const std::string& command_line);

}  // namespace aerial_lift
