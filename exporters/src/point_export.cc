#include "aerial_lift/exporters/point_export.h"

#include <chrono>
#include <vector>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/geo/crs_transform.h"

namespace aerial_lift {
namespace {

constexpr double kBoundsMargin = 1.0;  // metres

Eigen::AlignedBox3d boundsOf(const std::vector<Eigen::Vector3d>& points) {
  Eigen::AlignedBox3d bounds;
  for (const Eigen::Vector3d& p : points) bounds.extend(p);
  return bounds;
}

// `points`, converted in place; a point the target cannot express is an Error "out: problem".
void convert(const CrsTransform& transform, std::vector<Eigen::Vector3d>& points,
             const std::filesystem::path& out) {
  try {
    transform.fromEnu(points);
  } catch (const Error& e) {
    throw fileError(out, e.what());
  }
}

}  // namespace

Eigen::AlignedBox3d announcedBounds(const CrsTransform& transform, const Eigen::AlignedBox3d& enu) {
  std::vector<Eigen::Vector3d> samples;
  for (int corner = 0; corner < 8; ++corner)
    samples.push_back(enu.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
  const Eigen::Vector3d nearest = Eigen::Vector3d::Zero().cwiseMax(enu.min()).cwiseMin(enu.max());
  samples.emplace_back(nearest.x(), nearest.y(), enu.min().z());
  transform.fromEnu(samples);
  Eigen::AlignedBox3d bounds = boundsOf(samples);
  bounds.min().array() -= kBoundsMargin;
  bounds.max().array() += kBoundsMargin;
  return bounds;
}

PointExportSummary exportPoints(PointSource& enu_points, const Georeference& georeference,
                                const Crs& target, PointWriter& writer,
                                const std::filesystem::path& out, const ClassTable& classes,
                                const PointExportOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.chunk_points == 0)
    throw fileError(out, "the export chunk size must be at least 1 point");
  const CrsTransform transform = [&] {
    try {
      return CrsTransform(georeference, target);
    } catch (const Error& e) {
      throw fileError(out, e.what());
    }
  }();
  Progress progress("export " + out.filename().string(), enu_points.count(), "points");
  PointChunk chunk;
  // The next chunk, converted; false once the source is exhausted.
  auto readConverted = [&]() {
    if (!enu_points.read(options.chunk_points, chunk)) return false;
    convert(transform, chunk.positions, out);
    return true;
  };

  PointSetDescription description;
  if (!options.enu_bounds.isEmpty()) {
    try {
      description.bounds = announcedBounds(transform, options.enu_bounds);
    } catch (const Error& e) {
      throw fileError(out, e.what());
    }
  }
  bool more = readConverted();
  if (options.enu_bounds.isEmpty()) description.bounds = boundsOf(chunk.positions);
  description.count = enu_points.count();
  description.has_colors = enu_points.hasColors();
  description.has_labels = options.labels;
  description.crs = target;
  description.classes = &classes;
  description.software = options.software;
  writer.open(out, description);

  PointExportSummary summary;
  while (more) {
    summary.bounds.extend(boundsOf(chunk.positions));
    writer.write(chunk);
    summary.points += chunk.size();
    progress.advance(chunk.size());
    more = readConverted();
  }
  writer.commit();
  progress.finish();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace aerial_lift
