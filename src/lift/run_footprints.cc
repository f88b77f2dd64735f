#include "aerial_lift/lift/run_footprints.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/geometry/polygon_boolean.h"
#include "aerial_lift/lift/run_frame.h"

namespace aerial_lift {
namespace {

using nlohmann::json;

// Area below which a clipped footprint counts as uncut (m²).
constexpr double kClipTolerance = 1e-4;

json ringJson(const Ring& ring) {
  json points = json::array();
  for (const Eigen::Vector2d& p : ring.points) points.push_back({p.x(), p.y()});
  return points;
}

bool isConvex(const Ring& ring) {
  const std::size_t n = ring.points.size();
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = ring.points[(i + 1) % n] - ring.points[i], b = ring.points[(i + 2) % n] - ring.points[(i + 1) % n];
    const double cross = a.x() * b.y() - a.y() * b.x();
    if (std::abs(cross) <= 1e-6 * a.norm() * b.norm()) continue;  // straight on (the tiles' edges, cut every 5 m)
    if (sign == 0) sign = cross > 0 ? 1 : -1;
    else if ((cross > 0 ? 1 : -1) != sign) return false;
  }
  return true;
}

Ring ringFromJson(const json& value) {
  Ring ring;
  for (const json& p : value) ring.points.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
  return ring;
}

}  // namespace

void recordFootprints(Run& run, const std::optional<FootprintSource>& footprints) {
  run.setRecord("footprints", footprints ? json{{"source", footprints->source}, {"id_field", footprints->id_field}} : json());
  run.save();
}

std::optional<FootprintSource> recordedFootprints(const Run& run) {
  const json& record = run.record("footprints");
  if (record.is_null()) return std::nullopt;
  try {
    return FootprintSource{record.at("source").get<std::string>(), record.at("id_field").get<std::string>()};
  } catch (const json::exception& e) {
    throw fileError(run.folder() / "run.json", std::string("malformed \"footprints\" record: ") + e.what());
  }
}

void recordCoverage(Run& run, const MultiPolygon& coverage) {
  json parts = json::array();
  for (const Polygon& part : coverage) {
    json rings = json::array({ringJson(part.outer)});
    for (const Ring& hole : part.holes) rings.push_back(ringJson(hole));
    parts.push_back(rings);
  }
  run.setRecord("coverage", parts);
  run.save();
}

MultiPolygon runCoverage(const Run& run) {
  const json& record = run.record("coverage");
  MultiPolygon coverage;
  if (record.is_null()) {
    const SceneBox& box = run.box();
    Polygon rectangle;
    rectangle.outer.points = {box.min.head<2>(), {box.max.x(), box.min.y()}, box.max.head<2>(), {box.min.x(), box.max.y()}};
    coverage.push_back(rectangle);
    return coverage;
  }
  try {
    for (const json& part : record) {
      Polygon polygon;
      polygon.outer = ringFromJson(part.at(0));
      for (std::size_t r = 1; r < part.size(); ++r) polygon.holes.push_back(ringFromJson(part.at(r)));
      coverage.push_back(std::move(polygon));
    }
  } catch (const json::exception& e) {
    throw fileError(run.folder() / "run.json", std::string("malformed \"coverage\" record: ") + e.what());
  }
  return coverage;
}

FootprintRead readRunFootprints(const FootprintSource& footprints, const MultiPolygon& coverage, const RunFrame& frame) {
  Eigen::AlignedBox2d window;
  for (const Polygon& part : coverage)
    for (const Eigen::Vector2d& p : part.outer.points) window.extend(p);
  return readFootprints(footprints.source, footprints.id_field, frame.georeference, frame.georeference.origin().height,
                        window);
}

AppliedFootprints applyFootprints(const FootprintSource& footprints, const MultiPolygon& coverage, const RunFrame& frame,
                                  PointChunk& points) {
  AppliedFootprints applied;
  applied.read = readRunFootprints(footprints, coverage, frame);
  std::vector<MultiPolygon> outlines;
  // A footprint whose vertices all lie in a convex coverage lies wholly in it.
  const bool convex = coverage.size() == 1 && coverage.front().holes.empty() && isConvex(coverage.front().outer);
  const auto wholly_inside = [&](const MultiPolygon& outline) {
    if (!convex) return false;
    for (const Polygon& part : outline)
      for (const Eigen::Vector2d& p : part.outer.points)
        if (!contains(coverage, p)) return false;
    return true;
  };
  for (OfficialFootprint& footprint : applied.read.footprints) {
    // Exact clipping (CGAL) only for the footprints that reach beyond the coverage's edge.
    MultiPolygon inside = wholly_inside(footprint.outline) ? footprint.outline : intersection(footprint.outline, coverage);
    if (inside.empty()) {
      ++applied.outside;
      continue;
    }
    if (area(inside) < area(footprint.outline) - kClipTolerance) ++applied.clipped;
    outlines.push_back(inside);
    applied.given[static_cast<std::uint32_t>(outlines.size())] = {std::move(inside), footprint.id};
  }
  applied.assignment = assignFootprintIds(points, frame.classes.building(), outlines);
  Progress::message("footprints", std::to_string(outlines.size()) + " footprints of " + footprints.source + " (layer " +
                                      applied.read.layer + ", " + applied.read.crs + ") over the data, " +
                                      std::to_string(applied.clipped) + " cut by its edge; " +
                                      std::to_string(applied.assignment.outside) + " building points in none");
  return applied;
}

}  // namespace aerial_lift
