#include "aerial_lift/exporters/pgpointcloud_writer.h"

#include <cmath>
#include <sstream>

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/las_format.h"
#include "aerial_lift/scene/class_table.h"
#include "postgres_connection.h"

namespace aerial_lift {
namespace {

constexpr double kScale = 0.001;
// A patch record: X Y Z int32, Red Green Blue uint16, Classification uint8, BuildingId uint32,
// Confidence uint8.
constexpr std::size_t kRecordSize = 12 + 6 + 1 + 4 + 1;

struct Dimension {
  const char* name;
  int size;
  const char* interpretation;
  const char* description;
  bool scaled;
};

constexpr Dimension kDimensions[] = {
    {"X", 4, "int32_t", "X coordinate", true},
    {"Y", 4, "int32_t", "Y coordinate", true},
    {"Z", 4, "int32_t", "Z coordinate", true},
    {"Red", 2, "uint16_t", "red (8-bit x 257)", false},
    {"Green", 2, "uint16_t", "green (8-bit x 257)", false},
    {"Blue", 2, "uint16_t", "blue (8-bit x 257)", false},
    {"Classification", 1, "uint8_t", "LAS class code", false},
    {"BuildingId", 4, "uint32_t", "building instance id, 0 = none", false},
    {"Confidence", 1, "uint8_t", "label confidence 0-255", false},
};

std::string number(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

// The pgPointCloud schema document of the patch records (PC/1.1).
std::string schemaXml(const Eigen::Vector3d& offset) {
  std::string xml =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<pc:PointCloudSchema xmlns:pc=\"http://pointcloud.org/schemas/PC/1.1\" "
      "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\">\n";
  int position = 0;
  for (const Dimension& d : kDimensions) {
    xml += " <pc:dimension>\n  <pc:position>" + std::to_string(++position) + "</pc:position>\n";
    xml += "  <pc:size>" + std::to_string(d.size) + "</pc:size>\n";
    xml += "  <pc:description>" + std::string(d.description) + "</pc:description>\n";
    xml += "  <pc:name>" + std::string(d.name) + "</pc:name>\n";
    xml += "  <pc:interpretation>" + std::string(d.interpretation) + "</pc:interpretation>\n";
    if (d.scaled) {
      xml += "  <pc:scale>" + number(kScale) + "</pc:scale>\n";
      xml += "  <pc:offset>" + number(offset[position - 1]) + "</pc:offset>\n";
    }
    xml += " </pc:dimension>\n";
  }
  xml += " <pc:metadata>\n  <Metadata name=\"compression\">dimensional</Metadata>\n </pc:metadata>\n";
  return xml + "</pc:PointCloudSchema>\n";
}

}  // namespace

PgPointCloudWriter::PgPointCloudWriter(std::string dsn, std::string table, std::string run_id)
    : dsn_(std::move(dsn)), target_(describeTarget(dsn_)), table_(std::move(table)), run_id_(std::move(run_id)) {}

PgPointCloudWriter::~PgPointCloudWriter() = default;

void PgPointCloudWriter::open(const std::filesystem::path&, const PointSetDescription& description) {
  const std::string& target = target_;
  requireTableName(target, table_);
  if (run_id_.empty()) throw Error(target + ": a run id is required (patches are keyed by it)");
  if (description.has_labels && !description.classes)
    throw Error(target + ": a labelled point set needs its class table to map classes to LAS codes");
  description_ = description;
  las_codes_.fill(0);
  if (description.has_labels)
    for (const ClassInfo& info : description.classes->classes())
      if (info.id >= 0 && info.id < 256) las_codes_[info.id] = info.las_code;
  const bool has_extent = !description.bounds.isEmpty();
  offset_ = has_extent ? Eigen::Vector3d(description.bounds.min().array().floor()) : Eigen::Vector3d::Zero();
  // Cells of about one patch of points each, over the announced extent.
  const double area = has_extent ? std::max(1.0, description.bounds.sizes().head<2>().prod()) : 1.0;
  cell_size_ = std::sqrt(area * kPatchPoints / std::max<double>(1.0, static_cast<double>(description.count)));
  cells_.clear();
  written_ = 0;

  connection_ = std::make_unique<Connection>(dsn_, target);
  const Result extension = connection_->execute("SELECT 1 FROM pg_extension WHERE extname = 'pointcloud'");
  if (PQntuples(extension.get()) == 0)
    connection_->fail("the pointcloud extension is not installed in this database (CREATE EXTENSION "
                      "pointcloud; Debian: postgresql-15-pointcloud)");
  // The patches' format in a short transaction of its own: formats are shared by every table of
  // the database, and the lock that keeps two feeds from taking one pcid must not last a feed.
  const std::string srid =
      std::to_string(description.crs.projected() ? description.crs.horizontal_epsg : 0);
  const std::string schema = schemaXml(offset_);
  connection_->execute("BEGIN");
  connection_->execute("LOCK TABLE pointcloud_formats IN EXCLUSIVE MODE");
  Result format = connection_->execute(
      "SELECT pcid FROM pointcloud_formats WHERE srid = $1 AND schema = $2", {srid, schema});
  if (PQntuples(format.get()) == 0)
    format = connection_->execute(
        "INSERT INTO pointcloud_formats (pcid, srid, schema) "
        "SELECT coalesce(max(pcid), 0) + 1, $1, $2 FROM pointcloud_formats RETURNING pcid",
        {srid, schema});
  pcid_ = std::stoi(PQgetvalue(format.get(), 0, 0));
  connection_->execute("COMMIT");

  // The feed: one transaction, committed by commit().
  connection_->execute("BEGIN");
  connection_->execute("SET LOCAL lock_timeout = '30s'");
  const Result exists = connection_->execute("SELECT to_regclass($1) IS NOT NULL", {table_});
  if (std::string(PQgetvalue(exists.get(), 0, 0)) != "t") {
    connection_->execute("CREATE TABLE " + table_ +
                         " (id serial PRIMARY KEY, run_id text NOT NULL, pa pcpatch NOT NULL, "
                         "exported_at timestamptz NOT NULL DEFAULT now())");
    const std::string bare = table_.substr(table_.find('.') + 1);
    connection_->execute("CREATE INDEX " + bare + "_run_idx ON " + table_ + " (run_id)");
    connection_->execute("COMMENT ON COLUMN " + table_ + ".pa IS " +
                         sqlLiteral("points of one ground-plan cell, labelled by aerial_lift"));
  }
  connection_->execute("DELETE FROM " + table_ + " WHERE run_id = $1", {run_id_});
  connection_->prepare("insert_patch", "INSERT INTO " + table_ + " (run_id, pa) VALUES ($1, $2::pcpatch)");
}

void PgPointCloudWriter::write(const PointChunk& chunk) {
  if (!connection_) throw Error("PgPointCloudWriter::write needs an open writer");
  const std::size_t n = chunk.size();
  const bool colors = description_.has_colors, labels = description_.has_labels;
  if ((colors && chunk.colors.size() != n) ||
      (labels && (chunk.classes.size() != n || chunk.building_ids.size() != n || chunk.confidences.size() != n)))
    connection_->fail("a chunk lacks the announced colours or labels");
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = chunk.positions[i];
    std::array<std::uint8_t, kRecordSize> record{};
    for (int a = 0; a < 3; ++a) {
      const double q = std::nearbyint((p[a] - offset_[a]) / kScale);
      if (!(std::abs(q) < 2147483647.0))
        connection_->fail("point " + std::to_string(written_ + i) +
                          " lies outside the announced bounds (int32 at scale 0.001)");
      storeLe(record.data() + 4 * a, static_cast<std::int32_t>(q));
    }
    if (colors)
      for (int c = 0; c < 3; ++c)
        storeLe(record.data() + 12 + 2 * c, static_cast<std::uint16_t>(chunk.colors[i][c] * 257));
    if (labels) {
      record[18] = static_cast<std::uint8_t>(las_codes_[chunk.classes[i]]);
      storeLe(record.data() + 19, chunk.building_ids[i]);
      record[23] = chunk.confidences[i];
    }
    const auto cell = std::make_pair(static_cast<std::int64_t>(std::floor((p.x() - offset_.x()) / cell_size_)),
                                     static_cast<std::int64_t>(std::floor((p.y() - offset_.y()) / cell_size_)));
    std::vector<std::uint8_t>& pending = cells_[cell];
    pending.insert(pending.end(), record.begin(), record.end());
    if (pending.size() == kPatchPoints * kRecordSize) {
      insertPatch(pending);
      cells_.erase(cell);
    }
  }
  written_ += n;
}

std::string PgPointCloudWriter::patchHex(const std::vector<std::uint8_t>& points) const {
  // pgPointCloud's patch WKB, uncompressed: byte order (1: little), pcid, compression (0: none),
  // point count, the records.
  std::vector<std::uint8_t> wkb(13);
  wkb[0] = 1;
  storeLe(wkb.data() + 1, static_cast<std::uint32_t>(pcid_));
  storeLe<std::uint32_t>(wkb.data() + 5, 0);
  storeLe(wkb.data() + 9, static_cast<std::uint32_t>(points.size() / kRecordSize));
  wkb.insert(wkb.end(), points.begin(), points.end());
  static const char* const kDigits = "0123456789ABCDEF";
  std::string hex(2 * wkb.size(), '0');
  for (std::size_t i = 0; i < wkb.size(); ++i) {
    hex[2 * i] = kDigits[wkb[i] >> 4];
    hex[2 * i + 1] = kDigits[wkb[i] & 15];
  }
  return hex;
}

void PgPointCloudWriter::insertPatch(const std::vector<std::uint8_t>& points) {
  connection_->executePrepared("insert_patch", {run_id_, patchHex(points)});
}

void PgPointCloudWriter::commit() {
  if (!connection_) throw Error("PgPointCloudWriter::commit needs an open writer");
  for (const auto& [cell, points] : cells_) insertPatch(points);
  cells_.clear();
  connection_->execute("COMMIT");
  connection_.reset();
}

}  // namespace aerial_lift
