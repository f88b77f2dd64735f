#include "folder_server.h"

#include <httplib.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "aerial_lift/core/error.h"

namespace aerial_lift::cli {

bool isLoopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

namespace {

std::atomic<bool> interrupted{false};
extern "C" void onInterrupt(int) { interrupted = true; }

}  // namespace

void serveFolder(const std::filesystem::path& folder, const std::string& host, int port,
                 const std::function<void(const std::string& url)>& listening) {
  httplib::Server server;
  if (!server.set_mount_point("/", folder.string())) throw fileError(folder, "not a folder to serve");
  server.set_file_extension_and_mimetype_mapping("glb", "model/gltf-binary");
  server.set_file_extension_and_mimetype_mapping("bin", "application/octet-stream");
  server.set_file_extension_and_mimetype_mapping("json", "application/json");
  const int bound = port == 0 ? server.bind_to_any_port(host) : (server.bind_to_port(host, port) ? port : -1);
  if (bound < 0)
    throw Error("view: cannot listen on " + host + ":" + std::to_string(port) + " (in use, or not an address of this machine)");

  // SIGINT and SIGTERM, whichever thread (ours, TBB's) they land on, set a flag that a watcher
  // turns into a clean stop.
  interrupted = false;
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  struct sigaction previous_int {}, previous_term {};
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
  std::atomic<bool> finished{false};
  std::thread watcher([&] {
    while (!interrupted && !finished) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    server.stop();
  });
  const std::string shown = host.find(':') != std::string::npos ? "[" + host + "]" : host;
  listening("http://" + shown + ":" + std::to_string(bound) + "/");
  server.listen_after_bind();
  finished = true;
  watcher.join();
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

}  // namespace aerial_lift::cli
