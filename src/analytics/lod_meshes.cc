#include "aerial_lift/analytics/lod_meshes.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <utility>

#include "aerial_lift/analytics/mesh_validation.h"
#include "footprint_subdivision.h"
#include "step_lines.h"

namespace aerial_lift {
namespace {

using PlanePair = std::pair<int, int>;

PlanePair orderedPair(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// Where two roof planes have the same height, as a line in XY; nullopt for parallel planes.
std::optional<CutLine> creaseLine(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  const Eigen::Vector3d line(p[0] / p[2] - q[0] / q[2], p[1] / p[2] - q[1] / q[2], p[3] / p[2] - q[3] / q[2]);
  const double norm2 = line.head<2>().squaredNorm();
  if (norm2 < 1e-8) return std::nullopt;
  return CutLine{-line[2] * line.head<2>() / norm2, Eigen::Vector2d(-line[1], line[0])};
}

// A roof model: the footprint cut into cells, one plane per cell.
struct RoofModel {
  std::unique_ptr<FootprintSubdivision> subdivision;
  std::vector<int> cell_plane;
  double explained = 0.0;
};

// The raster cells inside the footprint, visited with their right and upper neighbours.
template <class Visit>
void forEachNeighbourPair(const RoofRaster& raster, Visit visit) {
  for (int j = 0; j < raster.height; ++j)
    for (int i = 0; i < raster.width; ++i) {
      const std::size_t k = raster.index(i, j);
      if (!raster.inside(k)) continue;
      if (i + 1 < raster.width && raster.inside(raster.index(i + 1, j)))
        visit(k, raster.index(i + 1, j), raster.origin + raster.cell * Eigen::Vector2d(i + 1, j + 0.5));
      if (j + 1 < raster.height && raster.inside(raster.index(i, j + 1)))
        visit(k, raster.index(i, j + 1), raster.origin + raster.cell * Eigen::Vector2d(i + 0.5, j + 1));
    }
}

double explainedShare(const std::vector<Eigen::Vector3d>& roof_points, double tolerance,
                      const std::function<std::optional<double>(const Eigen::Vector2d&)>& model_z) {
  if (roof_points.empty()) return 0.0;
  std::size_t explained = 0;
  for (const Eigen::Vector3d& p : roof_points) {
    const auto z = model_z(p.head<2>());
    if (z && std::abs(*z - p.z()) <= tolerance) ++explained;
  }
  return static_cast<double>(explained) / static_cast<double>(roof_points.size());
}

// The lower envelope of the well-supported planes: each cell takes the lowest plane at its
// sample. The cuts are the crease lines of the planes that meet on the envelope (as the raster
// sees it), or of every pair when `all_pairs`.
std::optional<RoofModel> envelopeModel(const MultiPolygon& footprint, const std::vector<Eigen::Vector4d>& planes,
                                       const std::vector<int>& members, const RoofRaster& raster,
                                       const std::vector<Eigen::Vector3d>& roof_points, bool all_pairs,
                                       const Lod22Options& options) {
  if (members.empty()) return std::nullopt;
  const auto lowest = [&](const Eigen::Vector2d& xy) {
    int best = members.front();
    for (int k : members)
      if (planeZ(planes[static_cast<std::size_t>(k)], xy) < planeZ(planes[static_cast<std::size_t>(best)], xy)) best = k;
    return best;
  };
  std::set<PlanePair> pairs;
  if (all_pairs) {
    for (std::size_t a = 0; a < members.size(); ++a)
      for (std::size_t b = a + 1; b < members.size(); ++b) pairs.insert(orderedPair(members[a], members[b]));
  } else {
    std::vector<int> label(raster.z.size(), -1);
    for (int j = 0; j < raster.height; ++j)
      for (int i = 0; i < raster.width; ++i)
        if (raster.inside(raster.index(i, j))) label[raster.index(i, j)] = lowest(raster.centre(i, j));
    forEachNeighbourPair(raster, [&](std::size_t a, std::size_t b, const Eigen::Vector2d&) {
      if (label[a] != label[b]) pairs.insert(orderedPair(label[a], label[b]));
    });
  }
  std::vector<CutLine> cuts;
  for (const auto& [a, b] : pairs)
    if (auto line = creaseLine(planes[static_cast<std::size_t>(a)], planes[static_cast<std::size_t>(b)]))
      cuts.push_back(*line);
  RoofModel model;
  model.subdivision = std::make_unique<FootprintSubdivision>(footprint, cuts);
  for (std::size_t c = 0; c < model.subdivision->cellCount(); ++c)
    model.cell_plane.push_back(lowest(model.subdivision->cellSample(c)));
  model.explained = explainedShare(roof_points, options.fit_tolerance_m, [&](const Eigen::Vector2d& xy) {
    return std::optional<double>(planeZ(planes[static_cast<std::size_t>(lowest(xy))], xy));
  });
  return model;
}

// Every raster cell inside the footprint labelled with a plane: cells without one take the label
// of the nearest labelled cell (breadth-first over the grid). Empty when no cell has a plane.
std::vector<int> filledPlaneLabels(const RoofRaster& raster) {
  std::vector<int> label = raster.plane;
  std::deque<std::size_t> queue;
  for (std::size_t k = 0; k < label.size(); ++k)
    if (raster.inside(k) && label[k] >= 0) queue.push_back(k);
  if (queue.empty()) return {};
  while (!queue.empty()) {
    const std::size_t k = queue.front();
    queue.pop_front();
    const int i = static_cast<int>(k % static_cast<std::size_t>(raster.width));
    const int j = static_cast<int>(k / static_cast<std::size_t>(raster.width));
    const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
    for (int n = 0; n < 4; ++n) {
      const int ni = i + di[n], nj = j + dj[n];
      if (ni < 0 || nj < 0 || ni >= raster.width || nj >= raster.height) continue;
      const std::size_t m = raster.index(ni, nj);
      if (!raster.inside(m) || label[m] >= 0) continue;
      label[m] = label[k];
      queue.push_back(m);
    }
  }
  return label;
}

// The footprint partitioned into the regions of the raster's plane labels: crease lines between
// neighbouring regions whose planes meet, step lines where they do not; each cell takes the label
// most of its raster cells carry.
std::optional<RoofModel> partitionModel(const MultiPolygon& footprint, const std::vector<Eigen::Vector4d>& planes,
                                        const RoofRaster& raster, const std::vector<Eigen::Vector3d>& roof_points,
                                        double dominant_direction, const Lod22Options& options) {
  const std::vector<int> label = filledPlaneLabels(raster);
  if (label.empty()) return std::nullopt;
  const int any_label = *std::max_element(label.begin(), label.end());
  std::set<PlanePair> neighbours;
  std::map<PlanePair, std::vector<Eigen::Vector2d>> step_samples;
  forEachNeighbourPair(raster, [&](std::size_t a, std::size_t b, const Eigen::Vector2d& boundary) {
    if (label[a] < 0 || label[b] < 0 || label[a] == label[b]) return;
    const PlanePair pair = orderedPair(label[a], label[b]);
    neighbours.insert(pair);
    const double step = planeZ(planes[static_cast<std::size_t>(pair.first)], boundary) -
                        planeZ(planes[static_cast<std::size_t>(pair.second)], boundary);
    if (std::abs(step) > options.step_min_m) step_samples[pair].push_back(boundary);
  });
  std::vector<CutLine> cuts;
  for (const auto& [a, b] : neighbours)
    if (auto line = creaseLine(planes[static_cast<std::size_t>(a)], planes[static_cast<std::size_t>(b)]))
      cuts.push_back(*line);
  const Eigen::Vector2d axis(std::cos(dominant_direction), std::sin(dominant_direction));
  const std::vector<Eigen::Vector2d> directions{axis, Eigen::Vector2d(-axis.y(), axis.x())};
  for (auto& [pair, samples] : step_samples)
    for (const CutLine& line : fitStepLines(samples, directions, options.step_tolerance_m, options.step_min_samples))
      cuts.push_back(line);

  RoofModel model;
  model.subdivision = std::make_unique<FootprintSubdivision>(footprint, cuts);
  const std::size_t cells = model.subdivision->cellCount();
  std::vector<std::map<int, std::size_t>> votes(cells);
  for (int j = 0; j < raster.height; ++j)
    for (int i = 0; i < raster.width; ++i) {
      const std::size_t k = raster.index(i, j);
      if (!raster.inside(k)) continue;
      const std::size_t cell = model.subdivision->cellAt(raster.centre(i, j));
      if (cell != FootprintSubdivision::npos) ++votes[cell][label[k]];
    }
  for (std::size_t c = 0; c < cells; ++c) {
    int best = -1;
    std::size_t best_votes = 0;
    for (const auto& [plane, count] : votes[c])
      if (count > best_votes) best = plane, best_votes = count;
    if (best < 0) {
      // A cell too small to hold a raster centre: the label of the raster cell under its sample,
      // else that of any labelled cell.
      const Eigen::Vector2d at = (model.subdivision->cellSample(c) - raster.origin) / raster.cell;
      const int i = std::clamp(static_cast<int>(at.x()), 0, raster.width - 1);
      const int j = std::clamp(static_cast<int>(at.y()), 0, raster.height - 1);
      best = label[raster.index(i, j)] >= 0 ? label[raster.index(i, j)] : any_label;
    }
    model.cell_plane.push_back(best);
  }
  model.explained = explainedShare(roof_points, options.fit_tolerance_m, [&](const Eigen::Vector2d& xy) -> std::optional<double> {
    const std::size_t cell = model.subdivision->cellAt(xy);
    if (cell == FootprintSubdivision::npos) return std::nullopt;
    return planeZ(planes[static_cast<std::size_t>(model.cell_plane[cell])], xy);
  });
  return model;
}

// The model's mesh if it is valid and its roof stays within the sanity bounds.
std::optional<BuildingMesh> validMesh(const RoofModel& model, const std::vector<Eigen::Vector4d>& planes,
                                      double floor_z, double roof_z_max, const Lod22Options& options) {
  auto mesh = model.subdivision->extrude(floor_z, planes, model.cell_plane);
  if (!mesh) return std::nullopt;
  for (std::size_t t = 0; t < mesh->triangles.size(); ++t) {
    if (mesh->surfaces[t] != SurfaceType::Roof) continue;
    for (std::uint32_t v : mesh->triangles[t]) {
      const double z = mesh->vertices[v].z();
      if (z < floor_z + options.min_wall_m || z > roof_z_max + options.max_above_m) return std::nullopt;
    }
  }
  if (!checkMesh(*mesh).valid) return std::nullopt;
  return mesh;
}

}  // namespace

std::optional<BuildingMesh> lod12Mesh(const MultiPolygon& footprint, double floor_z, double roof_z, double min_height_m) {
  const FootprintSubdivision subdivision(footprint, {});
  const double top = std::max(roof_z, floor_z + min_height_m);
  auto mesh = subdivision.extrude(floor_z, {Eigen::Vector4d(0, 0, 1, -top)}, std::vector<int>(subdivision.cellCount(), 0));
  if (!mesh || !checkMesh(*mesh).valid) return std::nullopt;
  return mesh;
}

std::optional<BuildingMesh> lod22Mesh(const MultiPolygon& footprint, double floor_z, double roof_z_max,
                                      const std::vector<DetectedPlane>& planes, const RoofRaster& raster,
                                      const std::vector<Eigen::Vector3d>& roof_points, double dominant_direction,
                                      const Lod22Options& options) {
  if (planes.empty() || roof_points.empty() || footprint.empty()) return std::nullopt;
  std::vector<Eigen::Vector4d> equations;
  std::vector<int> members;
  for (std::size_t k = 0; k < planes.size(); ++k) {
    equations.push_back(planes[k].plane);
    if (static_cast<double>(planes[k].inliers.size()) >= options.envelope_min_share * static_cast<double>(roof_points.size()))
      members.push_back(static_cast<int>(k));
  }

  auto envelope = envelopeModel(footprint, equations, members, raster, roof_points, false, options);
  auto partition = partitionModel(footprint, equations, raster, roof_points, dominant_direction, options);
  std::vector<RoofModel*> order;
  if (envelope) order.push_back(&*envelope);
  if (partition) {
    const bool better = !envelope || partition->explained > envelope->explained + options.prefer_partition_gain;
    order.insert(better ? order.begin() : order.end(), &*partition);
  }
  for (RoofModel* model : order) {
    if (model->explained < options.min_explained) continue;
    if (auto mesh = validMesh(*model, equations, floor_z, roof_z_max, options)) return mesh;
    if (envelope && model == &*envelope) {
      // The raster may have missed a small envelope face: cut along every crease and retry.
      auto complete = envelopeModel(footprint, equations, members, raster, roof_points, true, options);
      if (auto mesh = validMesh(*complete, equations, floor_z, roof_z_max, options)) return mesh;
    }
  }
  return std::nullopt;
}

}  // namespace aerial_lift
