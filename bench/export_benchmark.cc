#include "aerial_lift/bench/export_benchmark.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <random>
#include <thread>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/parallel.h"
#include "aerial_lift/core/scratch_path.h"
#include "aerial_lift/exporters/draco_point_writer.h"
#include "aerial_lift/exporters/las_writer.h"
#include "aerial_lift/exporters/ply_point_writer.h"
#include "aerial_lift/exporters/point_export.h"
#include "aerial_lift/geo/crs_transform.h"
#include "aerial_lift/pointcloud/las_reader.h"
#include "aerial_lift/scene/class_table.h"

#include "peak_memory.h"

namespace aerial_lift {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kLasTargetPointsPerSecond = 20e6;
constexpr double kLazTargetPointsPerSecond = 5e6;
constexpr double kHalfSide = 500.0;     // metres: a 1 km x 1 km city
constexpr double kBlock = 100.0;        // street grid
constexpr double kLot = 50.0;           // four lots per block
constexpr double kBuildingSide = 36.0;  // footprint side, centred on its lot

double secondsSince(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// The points of a chunk along a Z-order curve over 1 m cells: a survey delivers points in spatial
// runs (scan lines, tiles), which is what point compressors such as LAZ predict from.
PointChunk inSurveyOrder(const PointChunk& points) {
  const auto spread = [](std::uint32_t v) {
    std::uint64_t x = v;
    x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
    x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
    x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
    x = (x | (x << 2)) & 0x3333333333333333ull;
    return (x | (x << 1)) & 0x5555555555555555ull;
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto cell = [](double v) { return static_cast<std::uint32_t>(std::max(0.0, v + 2 * kHalfSide)); };
    keys[i] = {spread(cell(points.positions[i].x())) | (spread(cell(points.positions[i].y())) << 1),
               static_cast<std::uint32_t>(i)};
  }
  std::sort(keys.begin(), keys.end());
  PointChunk ordered;
  ordered.resize(points.size(), false, true, true);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::size_t from = keys[i].second;
    ordered.positions[i] = points.positions[from];
    ordered.colors[i] = points.colors[from];
    ordered.classes[i] = points.classes[from];
    ordered.building_ids[i] = points.building_ids[from];
    ordered.confidences[i] = points.confidences[from];
  }
  return ordered;
}

// Synthetic labelled points, drawn from one random stream.
class SyntheticCity {
 public:
  SyntheticCity(const ClassTable& classes, std::uint64_t stream) : classes_(classes), random_(stream) {}

  PointChunk chunk(std::size_t count) {
    PointChunk points;
    points.resize(count, false, true, true);
    for (std::size_t i = 0; i < count; ++i) point(points, i);
    return inSurveyOrder(points);
  }

 private:
  double uniform(double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(random_);
  }

  double ground(double x, double y) const {
    return 0.8 * std::sin(x / 170.0) + 0.5 * std::cos(y / 130.0);
  }

  // Lots are numbered over the city; each holds one building whose height follows from its number.
  double buildingHeight(int lot) const { return 8.0 + (lot * 7919 % 53); }

  void set(PointChunk& points, std::size_t i, const Eigen::Vector3d& p, int class_id,
           std::uint32_t building) {
    points.positions[i] = p;
    const auto& base = classes_.info(class_id).color;
    const int shade = static_cast<int>(uniform(-25.0, 25.0));
    for (int c = 0; c < 3; ++c)
      points.colors[i][c] = static_cast<std::uint8_t>(std::clamp(base[c] + shade + 40, 0, 255));
    points.classes[i] = static_cast<std::uint8_t>(class_id);
    points.building_ids[i] = building;
    points.confidences[i] = static_cast<std::uint8_t>(uniform(140.0, 255.99));
  }

  void point(PointChunk& points, std::size_t i) {
    const double kind = uniform(0.0, 1.0);
    const double x = uniform(-kHalfSide, kHalfSide), y = uniform(-kHalfSide, kHalfSide);
    if (kind < 0.40) {
      set(points, i, {x, y, ground(x, y) + uniform(-0.03, 0.03)}, classes_.ground(), 0);
    } else if (kind < 0.75) {
      // A building: the lot of (x, y), a point on its roof (70 %) or one of its four walls.
      const int lots_per_side = static_cast<int>(2 * kHalfSide / kLot);
      const int column = static_cast<int>((x + kHalfSide) / kLot),
                row = static_cast<int>((y + kHalfSide) / kLot);
      const int lot = row * lots_per_side + column;
      const Eigen::Vector2d centre(-kHalfSide + (column + 0.5) * kLot,
                                   -kHalfSide + (row + 0.5) * kLot);
      const double base = ground(centre.x(), centre.y()), height = buildingHeight(lot);
      const double h = kBuildingSide / 2;
      Eigen::Vector3d p;
      if (uniform(0.0, 1.0) < 0.7) {
        p = {centre.x() + uniform(-h, h), centre.y() + uniform(-h, h),
             base + height + uniform(-0.05, 0.05)};
      } else {
        const double along = uniform(-h, h), up = uniform(0.0, height);
        switch (static_cast<int>(uniform(0.0, 4.0))) {
          case 0: p = {centre.x() + along, centre.y() - h, base + up}; break;
          case 1: p = {centre.x() + h, centre.y() + along, base + up}; break;
          case 2: p = {centre.x() + along, centre.y() + h, base + up}; break;
          default: p = {centre.x() - h, centre.y() + along, base + up}; break;
        }
      }
      set(points, i, p, classes_.building(), static_cast<std::uint32_t>(lot + 1));
    } else if (kind < 0.88) {
      // A tree crown: a sphere of radius 4 m, 9 m up, at a street corner of the block grid.
      const double cx = std::round(x / kBlock) * kBlock, cy = std::round(y / kBlock) * kBlock;
      Eigen::Vector3d offset(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      offset = offset.normalized() * 4.0 * std::cbrt(uniform(0.0, 1.0));
      set(points, i, Eigen::Vector3d(cx + 6.0, cy + 6.0, ground(cx, cy) + 9.0) + offset,
          classes_.tree(), 0);
    } else if (kind < 0.92) {
      // A car: a 4.5 x 1.8 x 1.5 m box parked along a street (x on the block grid).
      const double street = std::round(x / kBlock) * kBlock + 4.0, at = std::round(y / 7.0) * 7.0;
      set(points, i,
          {street + uniform(-0.9, 0.9), at + uniform(-2.25, 2.25),
           ground(street, at) + uniform(0.0, 1.5)},
          classes_.car(), 0);
    } else {
      set(points, i, {x, y, ground(x, y) + uniform(0.0, 30.0)}, classes_.unlabelled(), 0);
    }
  }

  const ClassTable& classes_;
  std::mt19937_64 random_;
};

// The city as a point source (ENU): chunk k of `chunk_points` is drawn from its own random stream
// (the seed and k), so that every pass over the city (one per stage) yields the same points without
// any pass holding more than a chunk. Reads asking for fewer points than a chunk get a short chunk.
class SyntheticCitySource : public PointSource {
 public:
  SyntheticCitySource(const ClassTable& classes, std::uint32_t seed, std::uint64_t count, std::size_t chunk_points)
      : classes_(classes), seed_(seed), count_(count), chunk_points_(chunk_points) {}
  std::uint64_t count() const override { return count_; }
  bool hasNormals() const override { return false; }
  bool hasColors() const override { return true; }
  bool read(std::size_t max_points, PointChunk& chunk) override {
    chunk.clear();
    if (made_ >= count_) return false;
    const auto start = Clock::now();
    const std::size_t n =
        static_cast<std::size_t>(std::min<std::uint64_t>({chunk_points_, max_points, count_ - made_}));
    SyntheticCity city(classes_, (std::uint64_t{seed_} << 32) | chunks_);
    chunk = city.chunk(n);
    made_ += n;
    ++chunks_;
    seconds_ += secondsSince(start);
    return true;
  }
  // Time spent drawing points so far.
  double generationSeconds() const { return seconds_; }
  // A box that holds every point of the city (ground, roofs up to 61 m, tree crowns and cars at
  // the edge of the street grid).
  static Eigen::AlignedBox3d enuBounds() {
    return Eigen::AlignedBox3d(Eigen::Vector3d(-kHalfSide - 12, -kHalfSide - 12, -2.0),
                               Eigen::Vector3d(kHalfSide + 12, kHalfSide + 12, 63.0));
  }

 private:
  const ClassTable& classes_;
  std::uint32_t seed_;
  std::uint64_t count_;
  std::size_t chunk_points_;
  std::uint64_t made_ = 0, chunks_ = 0;
  double seconds_ = 0.0;
};

// Time spent in the calls it measures.
class StageTimer {
 public:
  template <class Action>
  void time(Action&& action) {
    const auto start = Clock::now();
    action();
    seconds_ += secondsSince(start);
  }
  double seconds() const { return seconds_; }

 private:
  double seconds_ = 0.0;
};

// The benchmark's folder, made now and removed however the benchmark ends.
std::filesystem::path madeFolder(const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) throw fileError(path, "cannot be created: " + error.message());
  return path;
}

nlohmann::json rate(double elapsed, std::uint64_t points) {
  return {{"seconds", elapsed}, {"points_per_second", elapsed > 0 ? points / elapsed : 0.0}};
}

// Reads a LAS or LAZ file back whole (raw records) and records the reading speed.
void recordReading(nlohmann::json& stage, const std::filesystem::path& path) {
  const auto start = Clock::now();
  LasReader reader(path);
  std::vector<std::uint8_t> records;
  std::uint64_t points = 0;
  while (reader.readRawRecords(std::size_t{1} << 20, records)) points += records.size() / reader.header().point_record_length;
  stage["read"] = rate(secondsSince(start), points);
}

// Adds the file's size to a stage's figures and removes the file.
void recordFile(nlohmann::json& stage, const std::filesystem::path& path, std::uint64_t points) {
  const auto bytes = std::filesystem::file_size(path);
  stage["bytes"] = bytes;
  stage["bytes_per_point"] = points ? static_cast<double>(bytes) / points : 0.0;
  stage["peak_rss_mb"] = peakRssMegabytes();
  std::filesystem::remove(path);
}

}  // namespace

nlohmann::json runExportBenchmark(const ExportBenchmarkOptions& options) {
  if (options.points == 0) throw Error("bench export needs at least 1 point");
  if (options.chunk_points == 0) throw Error("bench export needs chunks of at least 1 point");
  const ClassTable classes = ClassTable::defaults();
  const Georeference georeference = Georeference::atOrigin(22.5431, 113.9366, 0.0);
  const Crs utm = georeference.defaultCrs();
  const CrsTransform transform(georeference, utm);
  const ScratchPath scratch(
      madeFolder((options.folder.empty() ? std::filesystem::temp_directory_path() : options.folder) /
                 ("aerial_lift_bench_export_" + std::to_string(getpid()))));
  const std::uint64_t n = options.points;
  const std::uint64_t draco_points = std::min(n, options.draco_points);

  nlohmann::json result;
  result["points"] = n;
  result["chunk_points"] = options.chunk_points;
  result["crs"] = utm.code();
  result["threads"] = threadCount();
  result["hardware_threads"] = std::thread::hardware_concurrency();
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3) result["load_average_before"] = {load[0], load[1], load[2]};
  const Eigen::AlignedBox3d enu_bounds = SyntheticCitySource::enuBounds();
  result["enu_extent_m"] = {enu_bounds.sizes().x(), enu_bounds.sizes().y(), enu_bounds.sizes().z()};

  PointSetDescription description;
  description.count = n;
  description.bounds = announcedBounds(transform, enu_bounds);
  description.has_colors = description.has_labels = true;
  description.crs = utm;
  description.classes = &classes;
  nlohmann::json& stages = result["stages"];

  // One pass over the city: each chunk converted, then written as LAS and as PLY.
  {
    SyntheticCitySource city(classes, options.seed, n, options.chunk_points);
    LasWriter las, laz(LasWriter::Compression::Laz);
    PlyWriter ply;
    const std::filesystem::path las_path = scratch.path() / "points.las", ply_path = scratch.path() / "points.ply",
                                laz_path = scratch.path() / "points.laz";
    StageTimer conversion, las_time, ply_time, laz_time;
    las_time.time([&] { las.open(las_path, description); });
    ply_time.time([&] { ply.open(ply_path, description); });
    laz_time.time([&] { laz.open(laz_path, description); });
    PointChunk chunk;
    while (city.read(options.chunk_points, chunk)) {
      conversion.time([&] { transform.fromEnu(chunk.positions); });
      las_time.time([&] { las.write(chunk); });
      ply_time.time([&] { ply.write(chunk); });
      laz_time.time([&] { laz.write(chunk); });
    }
    const double las_in_write = las_time.seconds();
    las_time.time([&] { las.commit(); });
    ply_time.time([&] { ply.commit(); });
    laz_time.time([&] { laz.commit(); });
    result["generate_points_per_second"] = n / std::max(1e-9, city.generationSeconds());
    stages["enu_to_utm"] = rate(conversion.seconds(), n);
    stages["las"] = rate(las_time.seconds(), n);
    stages["las"]["seconds_in_write"] = las_in_write;
    stages["las"]["target_points_per_second"] = kLasTargetPointsPerSecond;
    stages["laz"] = rate(laz_time.seconds(), n);
    stages["laz"]["target_points_per_second"] = kLazTargetPointsPerSecond;
    recordReading(stages["las"], las_path);
    recordReading(stages["laz"], laz_path);
    stages["laz"]["compression_ratio"] = static_cast<double>(std::filesystem::file_size(las_path)) /
                                         static_cast<double>(std::filesystem::file_size(laz_path));
    recordFile(stages["laz"], laz_path, n);
    recordFile(stages["las"], las_path, n);
    stages["ply"] = rate(ply_time.seconds(), n);
    recordFile(stages["ply"], ply_path, n);
  }

  // The export pipeline as `export` runs it (conversion and LAS writing together), the drawing of
  // the points left out of its time.
  {
    SyntheticCitySource city(classes, options.seed, n, options.chunk_points);
    LasWriter writer;
    PointExportOptions export_options;
    export_options.enu_bounds = enu_bounds;
    export_options.chunk_points = options.chunk_points;
    const std::filesystem::path path = scratch.path() / "pipeline.las";
    const PointExportSummary summary = exportPoints(city, georeference, utm, writer, path, classes, export_options);
    stages["pipeline_las"] = rate(summary.seconds - city.generationSeconds(), summary.points);
    recordFile(stages["pipeline_las"], path, n);
  }
  result["peak_rss_mb_streaming"] = peakRssMegabytes();

  // Draco encodes a whole cloud at once (the format has no streamed encoding): the first
  // `draco_points` points, last, so that its memory shows apart from the streaming stages'.
  {
    SyntheticCitySource city(classes, options.seed, draco_points, options.chunk_points);
    DracoWriter draco;
    const std::filesystem::path path = scratch.path() / "points.drc";
    PointSetDescription draco_description = description;
    draco_description.count = draco_points;
    StageTimer draco_time;
    draco_time.time([&] { draco.open(path, draco_description); });
    PointChunk chunk;
    while (city.read(options.chunk_points, chunk)) {
      transform.fromEnu(chunk.positions);
      draco_time.time([&] { draco.write(chunk); });
    }
    draco_time.time([&] { draco.commit(); });
    stages["draco"] = rate(draco_time.seconds(), draco_points);
    stages["draco"]["points"] = draco_points;
    recordFile(stages["draco"], path, draco_points);
  }
  result["peak_rss_mb"] = peakRssMegabytes();
  if (getloadavg(load, 3) == 3) result["load_average_after"] = {load[0], load[1], load[2]};
  return result;
}

}  // namespace aerial_lift
