// aerial_lift: the command-line entry point. Parses the command line (CLI11), applies the global
// options, runs the chosen command and maps failures to exit codes: 0 success, 1 an error in the
// input or the work (one line on stderr), 2 a usage error (with the usage message).

#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <opencv2/core.hpp>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/parallel.h"
#include "aerial_lift/core/progress.h"
#include "command.h"

namespace {

// The first word that is not a global option names the command; CLI11 would only say that a
// command is missing, so an unknown one is reported here with the usage.
bool reportUnknownCommand(CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--threads") {
      ++i;
      continue;
    }
    if (!word.empty() && word[0] == '-') continue;
    for (const CLI::App* command : app.get_subcommands({}))
      if (command->check_name(word)) return false;
    std::fprintf(stderr, "aerial_lift: unknown command '%s'\n%s", word.c_str(), app.help().c_str());
    return true;
  }
  return false;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "aerial_lift: error: %s\n", message.c_str());
  return 1;
}

}  // namespace

namespace aerial_lift::cli {
std::vector<std::pair<std::string, CommandSetup>>& registeredCommands() {
  static std::vector<std::pair<std::string, CommandSetup>> commands;
  return commands;
}
}  // namespace aerial_lift::cli

int main(int argc, char** argv) {
  using namespace aerial_lift;
  // Training allocates and frees tens of megabytes every iteration; keeping freed memory in the heap
  // (rather than returning it to the kernel and faulting it back in) saves several percent of time.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's maximum
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  cli::GlobalOptions globals;
  CLI::App app{"aerial_lift " AERIAL_LIFT_VERSION
               ": multi-view aerial photogrammetry of a city -> semantic and building-instance "
               "fields -> georeferenced GIS deliverables",
               "aerial_lift"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "aerial_lift " AERIAL_LIFT_VERSION);
  app.option_defaults()->always_capture_default();
  app.add_flag("-q,--quiet", globals.quiet, "No progress on stderr")->configurable(false);
  app.add_option("--threads", globals.threads, "Worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  app.fallthrough();
  auto commands = cli::registeredCommands();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [name, setup] : commands) setup(app, globals);
  app.parse_complete_callback([&] {
    Progress::setQuiet(globals.quiet);
    setThreadCount(globals.threads);
  });
  if (reportUnknownCommand(app, argc, argv)) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message (and usage) to stderr
    return 2;
  } catch (const Error& e) {
    return fail(e.what());
  } catch (const cv::Exception& e) {
    return fail(std::string("OpenCV: ") + e.err);
  } catch (const std::bad_alloc&) {
    return fail("out of memory");
  } catch (const std::exception& e) {
    return fail(std::string("internal error: ") + e.what());
  }
  return 0;
}
