#pragma once
// A libpq connection for the PostgreSQL writers (PostGIS buildings, pgPointCloud points): every
// failure one line naming the server (never the password), results freed by their owners.

#include <libpq-fe.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aerial_lift {

// Multi-line server and libpq messages as one line.
std::string oneLine(std::string text);

// "PostgreSQL host=... port=... dbname=... user=..." from the DSN, without the password; Error
// when the DSN cannot be parsed.
std::string describeTarget(const std::string& dsn);

struct ResultDeleter {
  void operator()(PGresult* result) const { PQclear(result); }
};
using Result = std::unique_ptr<PGresult, ResultDeleter>;

// Parameter values as text; nullopt is SQL NULL.
using Parameters = std::vector<std::optional<std::string>>;

class Connection {
 public:
  // Connects (connect_timeout 10 s unless the DSN sets one); Error "target: cannot connect: ...".
  Connection(const std::string& dsn, std::string target);
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  Result execute(const std::string& sql, const Parameters& parameters = {});
  void prepare(const std::string& name, const std::string& sql);
  void executePrepared(const std::string& name, const Parameters& parameters);
  // Error "target: problem".
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  struct ConnectionDeleter {
    void operator()(PGconn* connection) const { PQfinish(connection); }
  };
  Result check(PGresult* raw, const std::string& what);

  std::unique_ptr<PGconn, ConnectionDeleter> connection_;
  std::string target_;
};

// Error "target: table name ... is not ..." unless `table` is a lower-case [schema.]name of letters,
// digits and _ (so that it can go into SQL unquoted).
void requireTableName(const std::string& target, const std::string& table);

// A SQL string literal.
std::string sqlLiteral(const std::string& text);

}  // namespace aerial_lift
