#pragma once
// Writes a labelled point set into PostgreSQL as pgPointCloud patches (Debian's
// postgresql-15-pointcloud): points grouped by ground-plan cells into patches of up to 1 000, in
// one transaction that replaces the rows of the same run, so that a re-run never doubles them.

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "aerial_lift/exporters/point_writer.h"

namespace aerial_lift {

class Connection;

// The database is given as a libpq connection string ("host=... dbname=..."); messages name it
// by target() only, which never holds the password. Table `table` (lower-case [schema.]name), created when missing:
//   id serial PRIMARY KEY, run_id text NOT NULL, pa pcpatch NOT NULL, exported_at timestamptz,
// with an index on run_id. The patches' schema (pointcloud_formats, one entry per SRID and
// offsets): X, Y, Z int32 at scale 0.001 (offsets: the bounds' minimum rounded down to the metre),
// Red, Green, Blue uint16 (8-bit x 257), Classification uint8 (the LAS code of the class),
// BuildingId uint32 (0 = none), Confidence uint8; SRID = the CRS's horizontal EPSG code, 0 for ENU.
// open() connects, checks the pointcloud extension, finds or adds the format (a transaction of its
// own), then starts the feed's transaction and deletes the run's rows; commit() commits; a writer
// destroyed before commit() rolls the feed back. Errors are one line naming the server.
class PgPointCloudWriter : public PointWriter {
 public:
  static constexpr std::size_t kPatchPoints = 1000;

  // Error when the connection string cannot be parsed.
  PgPointCloudWriter(std::string dsn, std::string table, std::string run_id);
  ~PgPointCloudWriter() override;

  // "PostgreSQL host=... port=... dbname=... user=...": the name to give exportPoints() as `out`.
  const std::string& target() const { return target_; }

  // `target`: a name for messages only (the database is the constructor's).
  void open(const std::filesystem::path& target, const PointSetDescription& description) override;
  void write(const PointChunk& chunk) override;
  void commit() override;

 private:
  void insertPatch(const std::vector<std::uint8_t>& points);
  std::string patchHex(const std::vector<std::uint8_t>& points) const;

  std::string dsn_;
  std::string target_;
  std::string table_;
  std::string run_id_;
  std::unique_ptr<Connection> connection_;
  PointSetDescription description_;
  Eigen::Vector3d offset_{0.0, 0.0, 0.0};
  double cell_size_ = 1.0;
  int pcid_ = 0;
  std::array<int, 256> las_codes_{};
  // Points waiting for their cell's patch to fill, as patch records.
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::uint8_t>> cells_;
  std::uint64_t written_ = 0;
};

}  // namespace aerial_lift
