#pragma once
// Serves a folder over HTTP (cpp-httplib) until the process gets SIGINT or SIGTERM: what `view`
// does with a run's viewer.

#include <filesystem>
#include <functional>
#include <string>

namespace aerial_lift::cli {

// Binds host:port (port 0: any free port), calls `listening(url)` once it accepts connections, and
// returns when interrupted. Error when the folder is missing or the address cannot be bound.
void serveFolder(const std::filesystem::path& folder, const std::string& host, int port,
                 const std::function<void(const std::string& url)>& listening);

// True for addresses only this machine reaches (127.x.x.x, ::1, localhost).
bool isLoopback(const std::string& host);

}  // namespace aerial_lift::cli
