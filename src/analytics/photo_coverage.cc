#include "aerial_lift/analytics/photo_coverage.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "aerial_lift/core/progress.h"
#include "triangle_tree.h"

namespace aerial_lift {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Sample {
  Eigen::Vector3d position;  // already offset in front of the surface
  Eigen::Vector3d normal;
  double weight = 1.0;       // wall area it stands for
};

double lod12Top(const Building& building) {
  double top = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : building.lod12.vertices) top = std::max(top, v.z());
  return top;
}

// A grid over the footprint at the LoD1.2 roof height, its spacing widened to keep at most about
// max_samples points; the centroid where no grid point falls inside.
std::vector<Sample> roofSamples(const Building& building, double top, const PhotoCoverageOptions& o) {
  const double spacing = std::max(o.sample_spacing_m, std::sqrt(building.footprint_area_m2 / o.max_samples_per_surface));
  Eigen::AlignedBox2d box;
  for (const Polygon& part : building.footprint)
    for (const Eigen::Vector2d& p : part.outer.points) box.extend(p);
  std::vector<Sample> samples;
  for (double y = box.min().y() + spacing / 2; y < box.max().y(); y += spacing)
    for (double x = box.min().x() + spacing / 2; x < box.max().x(); x += spacing)
      if (contains(building.footprint, {x, y}))
        samples.push_back({{x, y, top + o.offset_m}, Eigen::Vector3d::UnitZ(), 1.0});
  if (samples.empty()) {
    const Eigen::Vector2d c = centroid(building.footprint);
    samples.push_back({{c.x(), c.y(), top + o.offset_m}, Eigen::Vector3d::UnitZ(), 1.0});
  }
  return samples;
}

// Along every ring (outer counter-clockwise and holes clockwise, so the right-hand normal points
// out of the solid), at a third and two thirds of the wall height.
std::vector<Sample> wallSamples(const Building& building, double top, const PhotoCoverageOptions& o) {
  const double wall_height = top - building.ground_z;
  const double spacing = std::max(o.sample_spacing_m, perimeter(building.footprint) / o.max_samples_per_surface * 2.0);
  std::vector<Sample> samples;
  const auto add_ring = [&](const Ring& ring) {
    const std::size_t n = ring.points.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d a = ring.points[k], b = ring.points[(k + 1) % n];
      const double length = (b - a).norm();
      if (!(length > 0)) continue;
      const Eigen::Vector2d along = (b - a) / length;
      const Eigen::Vector3d normal(along.y(), -along.x(), 0.0);
      const int pieces = std::max(1, static_cast<int>(std::ceil(length / spacing)));
      for (int i = 0; i < pieces; ++i) {
        const Eigen::Vector2d p = a + (b - a) * ((i + 0.5) / pieces);
        for (double level : {1.0 / 3.0, 2.0 / 3.0})
          samples.push_back({Eigen::Vector3d(p.x(), p.y(), building.ground_z + level * wall_height) + o.offset_m * normal,
                             normal, length / pieces});
      }
    }
  };
  for (const Polygon& part : building.footprint) {
    add_ring(part.outer);
    for (const Ring& hole : part.holes) add_ring(hole);
  }
  return samples;
}

class Visibility {
 public:
  Visibility(const TriangleTree& occluders, double max_incidence_deg)
      : occluders_(occluders), min_cos_(std::cos(max_incidence_deg * kPi / 180.0)) {}

  bool sees(const View& view, const Sample& sample) const {
    const Eigen::Vector3d to_camera = view.center - sample.position;
    if (!(to_camera.dot(sample.normal) > min_cos_ * to_camera.norm())) return false;
    const Eigen::Vector3d c = view.toCamera(sample.position);
    if (!(c.z() > 0)) return false;
    const Eigen::Vector2d pixel = view.camera->normalizedToPixel(c.head<2>() / c.z());
    if (!(pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() < view.width() && pixel.y() < view.height())) return false;
    return !occluders_.blocks(sample.position, view.center);
  }

  // Whether another solid stands within `distance` in front of the wall sample.
  bool partyWall(const Sample& sample, double distance) const {
    return occluders_.blocks(sample.position, sample.position + distance * sample.normal);
  }

 private:
  const TriangleTree& occluders_;
  double min_cos_;
};

PhotoCoverage coverageOf(const Building& building, const std::vector<View>& views, const Visibility& visibility,
                         const PhotoCoverageOptions& o) {
  const double top = lod12Top(building);
  const std::vector<Sample> roof = roofSamples(building, top, o);
  std::vector<Sample> walls;
  for (const Sample& s : wallSamples(building, top, o))
    if (!visibility.partyWall(s, o.party_wall_m)) walls.push_back(s);
  PhotoCoverage coverage;
  std::vector<int> wall_photos(walls.size(), 0);
  for (const View& view : views) {
    std::size_t roof_seen = 0;
    for (const Sample& s : roof) roof_seen += visibility.sees(view, s) ? 1 : 0;
    if (static_cast<double>(roof_seen) >= o.roof_share * static_cast<double>(roof.size())) ++coverage.photos;
    for (std::size_t k = 0; k < walls.size(); ++k)
      if (wall_photos[k] < o.min_wall_photos && visibility.sees(view, walls[k])) ++wall_photos[k];
  }
  double seen = 0.0, total = 0.0;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    total += walls[k].weight;
    if (wall_photos[k] >= o.min_wall_photos) seen += walls[k].weight;
  }
  if (total > 0) coverage.walls_seen_fraction = seen / total;
  return coverage;
}

}  // namespace

std::vector<PhotoCoverage> photoCoverage(const std::vector<Building>& buildings, const std::vector<View>& views,
                                         const PhotoCoverageOptions& options) {
  std::vector<const BuildingMesh*> solids;
  for (const Building& b : buildings) solids.push_back(&b.lod12);
  const TriangleTree occluders(solids);
  const Visibility visibility(occluders, options.max_incidence_deg);
  std::vector<PhotoCoverage> coverage(buildings.size());
  Progress progress("photo coverage", buildings.size(), "buildings");
  tbb::parallel_for(std::size_t{0}, buildings.size(), [&](std::size_t k) {
    coverage[k] = coverageOf(buildings[k], views, visibility, options);
    progress.advance();
  });
  progress.finish();
  return coverage;
}

}  // namespace aerial_lift
