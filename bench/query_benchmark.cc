#include "aerial_lift/bench/query_benchmark.h"

#include <tbb/info.h>

#include <random>

#include "aerial_lift/core/error.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/trained_fields.h"
#include "aerial_lift/lift/point_query.h"
#include "aerial_lift/pointcloud/point_source.h"
#include "aerial_lift/scene/scene.h"
#include "peak_memory.h"

namespace aerial_lift {
namespace {

// The scene's dense points (held once in memory) cycled up to `total` points, jittered per pass.
class CycledPoints : public PointSource {
 public:
  CycledPoints(PointChunk points, std::uint64_t total) : points_(std::move(points)), total_(total) {}
  std::uint64_t count() const override { return total_; }
  bool hasNormals() const override { return !points_.normals.empty(); }
  bool hasColors() const override { return !points_.colors.empty(); }
  bool read(std::size_t max_points, PointChunk& chunk) override {
    chunk.clear();
    if (emitted_ >= total_) return false;
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(max_points, total_ - emitted_));
    chunk.resize(n, hasNormals(), hasColors(), false);
    std::normal_distribution<double> jitter(0.0, 0.02);
    for (std::size_t i = 0; i < n; ++i, ++emitted_) {
      const std::size_t k = static_cast<std::size_t>(emitted_ % points_.size());
      const bool first_pass = emitted_ < points_.size();
      chunk.positions[i] = points_.positions[k];
      if (!first_pass) chunk.positions[i] += Eigen::Vector3d(jitter(random_), jitter(random_), jitter(random_));
      if (hasNormals()) chunk.normals[i] = points_.normals[k];
      if (hasColors()) chunk.colors[i] = points_.colors[k];
    }
    return true;
  }

 private:
  PointChunk points_;
  std::uint64_t total_, emitted_ = 0;
  std::mt19937_64 random_{7};
};

PointChunk densePoints(const Scene& scene) {
  const auto source = scene.openDensePoints();
  PointChunk all = readAllPoints(*source);
  if (all.empty()) throw Error("query benchmark: the scene has no dense points");
  return all;
}

}  // namespace

nlohmann::json runQueryBenchmark(const QueryBenchmarkOptions& options) {
  const Run run = Run::open(options.run);
  const Scene scene = Scene::open(run.sceneFolder(), {false});
  const TrainedFields fields = TrainedFields::load(run);
  CycledPoints source(densePoints(scene), options.points);
  PointQuery query(fields, scene.trainViews(), source);
  PointChunk labelled;
  while (query.read(std::size_t{1} << 16, labelled)) {
    // Each labelled chunk is dropped: only the query is timed, and memory stays that of a chunk.
  }
  const QueryStatistics& statistics = query.statistics();
  return {{"points", statistics.points},
          {"seconds", statistics.seconds},
          {"points_per_second", statistics.points / std::max(1e-9, statistics.seconds)},
          {"labelled", statistics.labelled},
          {"peak_rss_mb", peakRssMegabytes()},
          {"threads", tbb::info::default_concurrency()}};
}

}  // namespace aerial_lift
