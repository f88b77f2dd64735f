#include "aerial_lift/exporters/postgis_writer.h"

#include <cstdio>
#include <optional>
#include <set>
#include <variant>

#include "aerial_lift/core/error.h"
#include "aerial_lift/exporters/ogr_building_geometry.h"
#include "aerial_lift/exporters/projected_building.h"
#include "postgres_connection.h"

namespace aerial_lift {
namespace {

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
                          sqlLiteral(attribute.description));
    connection_.execute("COMMENT ON COLUMN " + table_ + ".footprint IS " +
                        sqlLiteral("footprint, z = ground height"));
    connection_.execute("COMMENT ON COLUMN " + table_ + ".lod12 IS " + sqlLiteral("LoD 1.2 solid"));
    connection_.execute("COMMENT ON COLUMN " + table_ + ".lod22 IS " +
                        sqlLiteral("LoD 2.2 solid where roof planes were found"));
  }

  Connection& connection_;
  std::string table_;
  std::string srid_;
};

}  // namespace

void writePostgis(const std::string& dsn, const BuildingExportContext& context,
                  const std::string& table) {
  const std::string target = describeTarget(dsn);
  requireTableName(target, table);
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
