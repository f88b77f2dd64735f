#include "postgres_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "validator_tools.h"

namespace aerial_lift::testing {
namespace {

const std::string kBin = "/usr/lib/postgresql/15/bin/";
const std::string kInstall = "apt-get install postgresql-15-postgis-3";

// A TCP port that nothing listens on now (the kernel's pick for port 0).
int freeLocalPort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw std::runtime_error("cannot open a socket to find a free port");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  int port = 0;
  if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
      getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0)
    port = ntohs(address.sin_port);
  close(fd);
  if (port == 0) throw std::runtime_error("cannot find a free local port");
  return port;
}

}  // namespace

PostgresServer::PostgresServer() : folder_(std::make_unique<TempDir>()) {
  for (const char* tool : {"initdb", "pg_ctl", "pg_isready", "psql"})
    requireTool(kBin + tool, kInstall);
  if (!std::filesystem::exists("/usr/share/postgresql/15/extension/postgis.control"))
    throw std::runtime_error("PostGIS for PostgreSQL 15 is not installed: " + kInstall);
  if (geteuid() == 0) {
    requireTool("runuser", "apt-get install util-linux");
    const CommandResult owner = runCommand("chown postgres:postgres " + shellQuote(folder_->path().string()));
    if (owner.exit_code != 0)
      throw std::runtime_error("cannot give the test folder to the postgres user: " + owner.err);
  }
  const std::string data = (folder_->path() / "data").string();
  const CommandResult init = runCommand(asPostgres(
      "timeout 120 " + kBin + "initdb -D " + shellQuote(data) +
      " -U postgres -A trust -E UTF8 --no-sync --no-instructions"));
  if (init.exit_code != 0) throw std::runtime_error("initdb failed: " + init.out + init.err);
  start();
  try {
    query("CREATE DATABASE gis", "postgres");
    query("CREATE DATABASE plain", "postgres");
    query("CREATE EXTENSION postgis");
  } catch (...) {
    stop();
    throw;
  }
}

PostgresServer::~PostgresServer() { stop(); }

std::string PostgresServer::asPostgres(const std::string& command) const {
  return geteuid() == 0 ? "runuser -u postgres -- " + command : command;
}

void PostgresServer::start() {
  const std::string data = (folder_->path() / "data").string();
  const std::string log = (folder_->path() / "server.log").string();
  std::string failures;
  for (int attempt = 0; attempt < 3 && !running_; ++attempt) {
    port_ = freeLocalPort();
    const std::string options = "-p " + std::to_string(port_) + " -k " +
                                folder_->path().string() +
                                " -c listen_addresses=127.0.0.1 -c fsync=off";
    const CommandResult started = runCommand(asPostgres(
        "timeout 60 " + kBin + "pg_ctl -D " + shellQuote(data) + " -l " + shellQuote(log) +
        " -w -t 30 -o " + shellQuote(options) + " start"));
    if (started.exit_code != 0) {
      failures += "pg_ctl start (port " + std::to_string(port_) + "): " + started.out + started.err +
                  readFile(log) + "\n";
      runCommand(asPostgres("timeout 30 " + kBin + "pg_ctl -D " + shellQuote(data) +
                            " -m immediate -w -t 20 stop"));
      continue;
    }
    running_ = true;
  }
  if (!running_) throw std::runtime_error("the PostgreSQL test server did not start:\n" + failures);
  for (int waited = 0;; ++waited) {
    if (runCommand(kBin + "pg_isready -q -h 127.0.0.1 -t 2 -p " + std::to_string(port_)).exit_code == 0)
      return;
    if (waited >= 30) {
      stop();
      throw std::runtime_error("the PostgreSQL test server is not ready after 30 s: " + readFile(log));
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
}

void PostgresServer::stop() {
  if (!running_) return;
  const std::string data = (folder_->path() / "data").string();
  runCommand(asPostgres("timeout 30 " + kBin + "pg_ctl -D " + shellQuote(data) +
                        " -m immediate -w -t 20 stop"));
  // A postmaster that outlived pg_ctl (it hung) is killed by its own pid, never by name.
  std::ifstream pid_file(std::filesystem::path(data) / "postmaster.pid");
  pid_t pid = 0;
  if (pid_file >> pid && pid > 1) kill(pid, SIGKILL);
  running_ = false;
}

std::string PostgresServer::dsn(const std::string& database) const {
  return "host=127.0.0.1 port=" + std::to_string(port_) + " dbname=" + database + " user=postgres";
}

std::string PostgresServer::query(const std::string& sql, const std::string& database) const {
  const CommandResult result = runCommand("timeout 60 " + kBin + "psql " + shellQuote(dsn(database)) +
                                          " -X -At -v ON_ERROR_STOP=1 -c " + shellQuote(sql));
  if (result.exit_code != 0)
    throw std::runtime_error("psql failed on `" + sql + "`: " + result.err);
  return result.out;
}

}  // namespace aerial_lift::testing
