#include "aerial_lift/core/subprocess.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

namespace aerial_lift {
namespace {

CommandOutcome outcomeOf(int status) {
  if (status == -1) return {false, "could not be started"};
  if (WIFEXITED(status)) {
    const int code = WEXITSTATUS(status);
    // /bin/sh says 127 when the program is not found, 126 when it cannot run.
    if (code == 127) return {false, "exit code 127 (command not found)"};
    return {code == 0, "exit code " + std::to_string(code)};
  }
  if (WIFSIGNALED(status)) return {false, "killed by signal " + std::to_string(WTERMSIG(status))};
  return {false, "ended abnormally"};
}

}  // namespace

std::string shellQuote(const std::string& argument) {
  std::string quoted = "'";
  for (char c : argument) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

CommandOutcome runCommandLines(const std::string& command_line, const std::function<void(const std::string&)>& on_line) {
  FILE* pipe = popen(("(" + command_line + ") 2>&1").c_str(), "r");
  if (!pipe) return {false, "could not be started"};
  std::string line;
  try {
    for (int c = std::fgetc(pipe); c != EOF; c = std::fgetc(pipe)) {
      if (c == '\n' || c == '\r') {
        if (!line.empty()) on_line(line);
        line.clear();
      } else {
        line.push_back(static_cast<char>(c));
      }
    }
    if (!line.empty()) on_line(line);
  } catch (...) {
    pclose(pipe);  // waits for the command: no child is left behind
    throw;
  }
  return outcomeOf(pclose(pipe));
}

CommandOutcome runCommand(const std::string& command_line) { return outcomeOf(std::system(command_line.c_str())); }

}  // namespace aerial_lift
