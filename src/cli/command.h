#pragma once
// The contract between main() and the command kernels. Each command_<name>.cc registers itself
// with a static AERIAL_LIFT_COMMAND(...) object: it adds its CLI11 subcommand and a callback that
// does the work through library calls and throws aerial_lift::Error on bad input (main() turns that
// into one line on stderr and exit code 1).

#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace aerial_lift::cli {

struct GlobalOptions {
  bool quiet = false;
  int threads = 0;  // 0 = all cores
};

using CommandSetup = std::function<void(CLI::App& app, const GlobalOptions& globals)>;

// Commands in registration order (main() sorts them by name for --help).
std::vector<std::pair<std::string, CommandSetup>>& registeredCommands();

struct CommandRegistration {
  CommandRegistration(const char* name, CommandSetup setup) {
    registeredCommands().emplace_back(name, std::move(setup));
  }
};

#define AERIAL_LIFT_COMMAND(name, setup) \
  static const ::aerial_lift::cli::CommandRegistration kRegistration_##name{#name, setup}

}  // namespace aerial_lift::cli
