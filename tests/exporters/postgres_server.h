#pragma once
// A throwaway PostgreSQL 15 server with PostGIS for the PostGIS exporter's tests: initdb into a
// temporary folder (as the postgres user when run as root), started on a free local port with its
// socket in that folder, stopped and removed by the destructor.

#include <memory>
#include <string>

#include "test_support.h"

namespace aerial_lift::testing {

class PostgresServer {
 public:
  // Creates the databases "gis" (with the postgis extension) and "plain" (without). Throws
  // std::runtime_error saying what to install (postgresql-15-postgis-3) or what failed, with the
  // server log; a failed start leaves nothing running.
  PostgresServer();
  ~PostgresServer();
  PostgresServer(const PostgresServer&) = delete;
  PostgresServer& operator=(const PostgresServer&) = delete;

  // "host=127.0.0.1 port=<port> dbname=<database> user=postgres".
  std::string dsn(const std::string& database = "gis") const;
  // psql -At: one line per row, columns separated by '|'; throws std::runtime_error on an error.
  std::string query(const std::string& sql, const std::string& database = "gis") const;

 private:
  void start();
  void stop();
  std::string asPostgres(const std::string& command) const;

  std::unique_ptr<TempDir> folder_;
  int port_ = 0;
  bool running_ = false;
};

}  // namespace aerial_lift::testing
