// aerial_lift view RUN [--port 8080] [--host 127.0.0.1]: writes the run's web viewer to RUN/viewer
// (as `export --format viewer` does) and serves it over HTTP until Ctrl-C. Loopback only unless
// --host names another address; then stderr says who can see the run.

#include <iostream>
#include <memory>

#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/lift/run_frame.h"
#include "command.h"
#include "folder_server.h"
#include "run_viewer.h"

namespace aerial_lift::cli {
namespace {

struct ViewOptions {
  std::string run;
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string crs;
};

void setupView(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* command = app.add_subcommand("view", "Open the run in a web browser: points, buildings, footprints, cameras");
  command->add_option("run", o->run, "Run folder (after query)")->required();
  command->add_option("--port", o->port, "TCP port (0: any free port)")->check(CLI::Range(0, 65535));
  command->add_option("--host", o->host, "Address to listen on; anything but loopback lets other machines see the run");
  command->add_option("--crs", o->crs, "CRS of the attributes shown for a building (as export --crs)");
  command->callback([o] {
    Run run = Run::open(o->run);
    const std::filesystem::path folder = run.folder() / "viewer";
    {
      const RunLock lock(run.folder());
      const RunFrame frame = openRunFrame(run);
      writeRunViewer(run, frame, folder, frame.georeference.resolveCrs(o->crs));
    }
    if (!isLoopback(o->host))
      std::cerr << "[view] listening on " << o->host
                << ": every machine that can reach this address can see the run (use --host 127.0.0.1 to keep it local)"
                << std::endl;
    serveFolder(folder, o->host, o->port, [](const std::string& url) {
      std::cout << url << std::endl;
      Progress::message("view", "serving " + url + " (Ctrl-C stops)");
    });
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(view, setupView);

}  // namespace aerial_lift::cli
