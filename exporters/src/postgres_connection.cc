#include "postgres_connection.h"

#include <cctype>
#include <regex>

#include "aerial_lift/core/error.h"

namespace aerial_lift {

std::string oneLine(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  std::string line;
  for (char c : text) {
    if (c == '\n') {
      line += "; ";
      continue;
    }
    if (c == '\r' || c == '\t') c = ' ';
    if (c != ' ' || line.empty() || line.back() != ' ') line += c;
  }
  return line;
}

std::string describeTarget(const std::string& dsn) {
  char* parse_error = nullptr;
  PQconninfoOption* options = PQconninfoParse(dsn.c_str(), &parse_error);
  if (!options) {
    const std::string problem = parse_error ? oneLine(parse_error) : "out of memory";
    PQfreemem(parse_error);
    throw Error("PostgreSQL connection string: " + problem);
  }
  std::string target = "PostgreSQL";
  for (const std::string wanted : {"host", "hostaddr", "port", "dbname", "user"})
    for (PQconninfoOption* option = options; option->keyword; ++option)
      if (option->keyword == wanted && option->val && *option->val)
        target += " " + wanted + "=" + option->val;
  PQconninfoFree(options);
  return target;
}

Connection::Connection(const std::string& dsn, std::string target) : target_(std::move(target)) {
  const char* const keywords[] = {"connect_timeout", "application_name", "dbname", nullptr};
  const char* const values[] = {"10", "aerial_lift", dsn.c_str(), nullptr};
  // libpq answers a failed connection with a connection object too, which must be finished:
  // held from here on, so that the throws below release it.
  connection_.reset(PQconnectdbParams(keywords, values, 1));
  if (!connection_) fail("cannot connect: out of memory");
  if (PQstatus(connection_.get()) != CONNECTION_OK)
    fail("cannot connect: " + oneLine(PQerrorMessage(connection_.get())));
  PQsetNoticeProcessor(connection_.get(), [](void*, const char*) {}, nullptr);
}

Result Connection::execute(const std::string& sql, const Parameters& parameters) {
  std::vector<const char*> values;
  for (const auto& parameter : parameters) values.push_back(parameter ? parameter->c_str() : nullptr);
  return check(PQexecParams(connection_.get(), sql.c_str(), static_cast<int>(values.size()), nullptr,
                            values.data(), nullptr, nullptr, 0),
               sql);
}

void Connection::prepare(const std::string& name, const std::string& sql) {
  check(PQprepare(connection_.get(), name.c_str(), sql.c_str(), 0, nullptr), sql);
}

void Connection::executePrepared(const std::string& name, const Parameters& parameters) {
  std::vector<const char*> values;
  for (const auto& parameter : parameters) values.push_back(parameter ? parameter->c_str() : nullptr);
  check(PQexecPrepared(connection_.get(), name.c_str(), static_cast<int>(values.size()), values.data(),
                       nullptr, nullptr, 0),
        name);
}

void Connection::fail(const std::string& problem) const { throw Error(target_ + ": " + problem); }

Result Connection::check(PGresult* raw, const std::string& what) {
  Result result(raw);
  const ExecStatusType status = result ? PQresultStatus(result.get()) : PGRES_FATAL_ERROR;
  if (status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK) return result;
  const char* primary = result ? PQresultErrorField(result.get(), PG_DIAG_MESSAGE_PRIMARY) : nullptr;
  const char* detail = result ? PQresultErrorField(result.get(), PG_DIAG_MESSAGE_DETAIL) : nullptr;
  std::string message = primary ? primary : PQerrorMessage(connection_.get());
  if (detail) message += " (" + std::string(detail) + ")";
  fail(oneLine(message) + " (in: " + oneLine(what.substr(0, 48)) + (what.size() > 48 ? "...)" : ")"));
}

void requireTableName(const std::string& target, const std::string& table) {
  if (!std::regex_match(table, std::regex("([a-z_][a-z0-9_]{0,62}\\.)?[a-z_][a-z0-9_]{0,62}")))
    throw Error(target + ": table name \"" + table +
                "\" is not a lower-case [schema.]name of letters, digits and _");
}

std::string sqlLiteral(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace aerial_lift
