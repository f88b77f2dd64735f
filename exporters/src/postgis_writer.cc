#include "aerial_lift/exporters/postgis_writer.h"

#include <libpq-fe.h>

#include <cctype>
#include <cstdio>
#include <memory>
#include <optional>
#include <regex>
#include <set>
#include <variant>

#include "aerial_lift/core/error.h"
#include "aerial_lift/exporters/ogr_building_geometry.h"
#include "aerial_lift/exporters/projected_building.h"

namespace aerial_lift {
namespace {

// Multi-line server and libpq messages as one line.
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

// "PostgreSQL host=... port=... dbname=... user=..." from the DSN, without the password.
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

struct ResultDeleter {
  void operator()(PGresult* result) const { PQclear(result); }
};
using Result = std::unique_ptr<PGresult, ResultDeleter>;

struct ConnectionDeleter {
  void operator()(PGconn* connection) const { PQfinish(connection); }
};

// Parameter values as text; nullopt is SQL NULL.
using Parameters = std::vector<std::optional<std::string>>;

class Connection {
 public:
  Connection(const std::string& dsn, std::string target) : target_(std::move(target)) {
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
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  Result execute(const std::string& sql, const Parameters& parameters = {}) {
    std::vector<const char*> values;
    for (const auto& parameter : parameters) values.push_back(parameter ? parameter->c_str() : nullptr);
    return check(PQexecParams(connection_.get(), sql.c_str(), static_cast<int>(values.size()), nullptr,
                              values.data(), nullptr, nullptr, 0),
                 sql);
  }

  void prepare(const std::string& name, const std::string& sql) {
    check(PQprepare(connection_.get(), name.c_str(), sql.c_str(), 0, nullptr), sql);
  }

  void executePrepared(const std::string& name, const Parameters& parameters) {
    std::vector<const char*> values;
    for (const auto& parameter : parameters) values.push_back(parameter ? parameter->c_str() : nullptr);
    check(PQexecPrepared(connection_.get(), name.c_str(), static_cast<int>(values.size()), values.data(),
                         nullptr, nullptr, 0),
          name);
  }

  [[noreturn]] void fail(const std::string& problem) const { throw Error(target_ + ": " + problem); }

 private:
  Result check(PGresult* raw, const std::string& what) {
    Result result(raw);
    const ExecStatusType status = result ? PQresultStatus(result.get()) : PGRES_FATAL_ERROR;
    if (status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK) return result;
    const char* primary = result ? PQresultErrorField(result.get(), PG_DIAG_MESSAGE_PRIMARY) : nullptr;
    const char* detail = result ? PQresultErrorField(result.get(), PG_DIAG_MESSAGE_DETAIL) : nullptr;
    std::string message = primary ? primary : PQerrorMessage(connection_.get());
    if (detail) message += " (" + std::string(detail) + ")";
    fail(oneLine(message) + " (in: " + oneLine(what.substr(0, 48)) + (what.size() > 48 ? "...)" : ")"));
  }

  std::unique_ptr<PGconn, ConnectionDeleter> connection_;
  std::string target_;
};

std::string sqlType(AttributeType type) {
  switch (type) {
    case AttributeType::Integer: return "bigint";
    case AttributeType::Real: return "double precision";
    case AttributeType::Text: return "text";
  }
  return "text";
}

std::optional<std::string> parameter(const AttributeValue& value) {
  return std::visit(
      [](const auto& v) -> std::optional<std::string> {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return std::nullopt;
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          return std::to_string(v);
        } else if constexpr (std::is_same_v<T, double>) {
          char text[32];
          std::snprintf(text, sizeof text, "%.17g", v);
          return std::string(text);
        } else {
          return v;
        }
      },
      value);
}

class TableWriter {
 public:
  TableWriter(Connection& connection, const std::string& table, int srid)
      : connection_(connection), table_(table), srid_(std::to_string(srid)) {}

  void prepareTable() {
    requirePostgis();
    const Result exists = connection_.execute("SELECT to_regclass($1) IS NOT NULL", {table_});
    if (std::string(PQgetvalue(exists.get(), 0, 0)) == "t") {
      requireSrid();
      addNewAttributeColumns();
    } else {
      create();
    }
  }

  void replaceRun(const std::string& run_id, const std::string& software,
                  const std::vector<ProjectedBuilding>& buildings) {
    connection_.execute("DELETE FROM " + table_ + " WHERE run_id = $1", {run_id});
    const auto& attributes = buildingAttributes();
    std::string columns = "run_id", values = "$1";
    int n = 1;
    for (const BuildingAttribute& attribute : attributes) {
      columns += ", " + attribute.name;
      values += ", $" + std::to_string(++n);
    }
    for (const char* geometry : {"footprint", "lod12", "lod22"}) {
      columns += std::string(", ") + geometry;
      values += ", ST_GeomFromText($" + std::to_string(++n) + ", " + srid_ + ")";
    }
    columns += ", software";
    values += ", $" + std::to_string(++n);
    connection_.prepare("insert_building",
                        "INSERT INTO " + table_ + " (" + columns + ") VALUES (" + values + ")");
    for (const ProjectedBuilding& building : buildings) {
      Parameters row = {run_id};
      for (const AttributeValue& value : building.attributes) row.push_back(parameter(value));
      row.push_back(isoWkt(*footprintGeometry(building, true)));
      row.push_back(isoWkt(*meshPolyhedralSurface(building.lod12)));
      row.push_back(building.lod22 ? std::optional<std::string>(isoWkt(*meshPolyhedralSurface(*building.lod22)))
                                   : std::nullopt);
      row.push_back(software.empty() ? std::nullopt : std::optional<std::string>(software));
      connection_.executePrepared("insert_building", row);
    }
  }

 private:
  void requirePostgis() {
    const Result postgis = connection_.execute("SELECT 1 FROM pg_extension WHERE extname = 'postgis'");
    if (PQntuples(postgis.get()) == 0)
      connection_.fail("the PostGIS extension is not installed in this database (CREATE EXTENSION postgis)");
  }

  void requireSrid() {
    const Result srid = connection_.execute(
        "SELECT postgis_typmod_srid(atttypmod) FROM pg_attribute "
        "WHERE attrelid = to_regclass($1) AND attname = 'footprint' AND NOT attisdropped",
        {table_});
    if (PQntuples(srid.get()) == 0) connection_.fail("table " + table_ + " has no footprint column");
    const std::string existing = PQgetvalue(srid.get(), 0, 0);
    if (existing != srid_)
      connection_.fail("table " + table_ + " holds geometries of SRID " + existing +
                       ", this export is SRID " + srid_ + ": choose another table");
  }

  // A table written by an older version lacks the attributes added since. ALTER TABLE only for the
  // missing ones: it locks the table against its readers until the export commits.
  void addNewAttributeColumns() {
    const Result present = connection_.execute(
        "SELECT attname FROM pg_attribute WHERE attrelid = to_regclass($1) AND attnum > 0 AND NOT attisdropped", {table_});
    std::set<std::string> columns;
    for (int row = 0; row < PQntuples(present.get()); ++row) columns.insert(PQgetvalue(present.get(), row, 0));
    for (const BuildingAttribute& attribute : buildingAttributes())
      if (!columns.count(attribute.name))
        connection_.execute("ALTER TABLE " + table_ + " ADD COLUMN " + attribute.name + " " + sqlType(attribute.type));
  }

  void create() {
    std::string columns = "run_id text NOT NULL";
    for (const BuildingAttribute& attribute : buildingAttributes())
      columns += ", " + attribute.name + " " + sqlType(attribute.type) +
                 (attribute.name == "building_id" ? " NOT NULL" : "");
    columns += ", footprint geometry(MultiPolygonZ, " + srid_ + ") NOT NULL";
    columns += ", lod12 geometry(PolyhedralSurfaceZ, " + srid_ + ") NOT NULL";
    columns += ", lod22 geometry(PolyhedralSurfaceZ, " + srid_ + ")";
    columns += ", software text, exported_at timestamptz NOT NULL DEFAULT now()";
    columns += ", PRIMARY KEY (run_id, building_id)";
    connection_.execute("CREATE TABLE " + table_ + " (" + columns + ")");
    const std::string bare = table_.substr(table_.find('.') + 1);
    connection_.execute("CREATE INDEX " + bare + "_footprint_gix ON " + table_ + " USING GIST (footprint)");
    for (const BuildingAttribute& attribute : buildingAttributes())
      connection_.execute("COMMENT ON COLUMN " + table_ + "." + attribute.name + " IS " +
                          literal(attribute.description));
    connection_.execute("COMMENT ON COLUMN " + table_ + ".footprint IS " +
                        literal("footprint, z = ground height"));
    connection_.execute("COMMENT ON COLUMN " + table_ + ".lod12 IS " + literal("LoD 1.2 solid"));
    connection_.execute("COMMENT ON COLUMN " + table_ + ".lod22 IS " +
                        literal("LoD 2.2 solid where roof planes were found"));
  }

  // A SQL string literal.
  static std::string literal(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
    return quoted + "'";
  }

  Connection& connection_;
  std::string table_;
  std::string srid_;
};

}  // namespace

void writePostgis(const std::string& dsn, const BuildingExportContext& context,
                  const std::string& table) {
  const std::string target = describeTarget(dsn);
  if (!std::regex_match(table, std::regex("([a-z_][a-z0-9_]{0,62}\\.)?[a-z_][a-z0-9_]{0,62}")))
    throw Error(target + ": table name \"" + table +
                "\" is not a lower-case [schema.]name of letters, digits and _");
  if (context.run_id.empty()) throw Error(target + ": a run id is required (rows are keyed by it)");
  const std::vector<ProjectedBuilding> buildings = projectBuildings(context, target);

  Connection connection(dsn, target);
  connection.execute("BEGIN");
  connection.execute("SET LOCAL lock_timeout = '30s'");
  TableWriter writer(connection, table, context.crs.projected() ? context.crs.horizontal_epsg : 0);
  writer.prepareTable();
  writer.replaceRun(context.run_id, context.software, buildings);
  connection.execute("COMMIT");
}

}  // namespace aerial_lift
