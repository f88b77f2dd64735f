#pragma once
// The streaming point export (DESIGN.md §5): labelled chunks in the scene's ENU frame, every point
// converted to the output CRS and handed to a PointWriter; memory bounded by the chunk size.

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "aerial_lift/exporters/point_writer.h"
#include "aerial_lift/geo/crs.h"
#include "aerial_lift/geo/georeference.h"
#include "aerial_lift/pointcloud/point_source.h"

namespace aerial_lift {

class ClassTable;
class CrsTransform;

struct PointExportOptions {
  // A box of the ENU frame that holds every point (e.g. the scene box). Its corners (and the point
  // of its floor nearest to the origin, where ellipsoidal heights are lowest), converted, plus 1 m
  // are the bounds announced to the writer before the first point (LAS offsets, Draco origin).
  // Left empty, the converted bounds of the first chunk are announced instead: the writers only
  // need an origin near the data (LAS records the exact bounds at commit, Draco quantises over the
  // points it received).
  Eigen::AlignedBox3d enu_bounds;
  std::size_t chunk_points = std::size_t{1} << 20;
  bool labels = true;    // the chunks carry classes, building ids and confidences
  std::string software;  // recorded in the file; "aerial_lift <version>" when empty
};

struct PointExportSummary {
  std::uint64_t points = 0;
  Eigen::AlignedBox3d bounds;  // of the written points, in the output CRS
  double seconds = 0.0;
};

// The output-CRS bounds of an ENU box, as announced to a writer: its corners and the point of its
// floor horizontally nearest to the ENU origin (the ellipsoid falls away from the tangent plane
// with distance, so heights are lowest there), converted, plus 1 m for the slight bending of the
// box's edges by the map projection. A corner the target cannot express is an Error.
Eigen::AlignedBox3d announcedBounds(const CrsTransform& transform, const Eigen::AlignedBox3d& enu);

// Reads `enu_points` to the end in chunks, converts every position with CrsTransform(georeference,
// target) (in parallel), and writes them through `writer`, which it opens at `out` (count:
// enu_points.count(); colours when the source has them; labels per options; `classes`; `target`)
// and commits. Progress "export <file name>" in points/s. Errors are one line "out: problem"; a
// point that `target` cannot express (e.g. a forced UTM zone far from the scene) is reported before
// the writer opens when it lies in the first chunk or options.enu_bounds shows it. After an error
// the writer is left uncommitted: once destroyed, it leaves nothing at `out`.
PointExportSummary exportPoints(PointSource& enu_points, const Georeference& georeference,
                                const Crs& target, PointWriter& writer,
                                const std::filesystem::path& out, const ClassTable& classes,
                                const PointExportOptions& options = {});

}  // namespace aerial_lift
