// Footprint outlines are traced directly from the building's cell grid (exact corners, courtyards
// as holes); no polygon library is needed for orthogonal cells.
#include "aerial_lift/synth/city.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace aerial_lift {
namespace {

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

double signedArea(const std::vector<Eigen::Vector2d>& ring) {
  double area = 0.0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Eigen::Vector2d& a = ring[k];
    const Eigen::Vector2d& b = ring[(k + 1) % ring.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * area;
}

// Nearest road line of a sorted set: index, or -1 when there is none.
int nearestLine(const std::vector<double>& lines, double value) {
  if (lines.empty()) return -1;
  const auto upper = std::lower_bound(lines.begin(), lines.end(), value);
  int best = static_cast<int>(upper - lines.begin());
  if (best == static_cast<int>(lines.size())) return best - 1;
  if (best > 0 && value - lines[best - 1] < lines[best] - value) --best;
  return best;
}

}  // namespace

std::string roofShapeName(RoofShape shape) {
  switch (shape) {
    case RoofShape::Flat:
      return "flat";
    case RoofShape::Gable:
      return "gable";
    case RoofShape::Hip:
      return "hip";
  }
  return "flat";
}

bool CityBuilding::cellInside(int i, int j) const {
  if (i < 0 || j < 0 || i >= nx() || j >= ny()) return false;
  return inside[static_cast<std::size_t>(j * nx() + i)] != 0;
}

Eigen::Vector2d CityBuilding::toWorld(const Eigen::Vector2d& local) const {
  const double c = std::cos(angle), s = std::sin(angle);
  return origin + Eigen::Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y());
}

Eigen::Vector2d CityBuilding::toLocal(const Eigen::Vector2d& world) const {
  const double c = std::cos(angle), s = std::sin(angle);
  const Eigen::Vector2d d = world - origin;
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

int CityBuilding::cellAt(const Eigen::Vector2d& local) const {
  if (local.x() < xs.front() || local.x() >= xs.back() || local.y() < ys.front() || local.y() >= ys.back())
    return -1;
  int i = 0, j = 0;
  while (i + 1 < nx() && local.x() >= xs[static_cast<std::size_t>(i + 1)]) ++i;
  while (j + 1 < ny() && local.y() >= ys[static_cast<std::size_t>(j + 1)]) ++j;
  return cellInside(i, j) ? j * nx() + i : -1;
}

bool CityBuilding::containsLocal(const Eigen::Vector2d& local) const { return cellAt(local) >= 0; }

std::vector<std::vector<Eigen::Vector2d>> CityBuilding::footprintRings() const {
  // Boundary edges of the inside cells, each directed with the inside on its left; vertices are
  // grid corners (i, j), so loops are traced exactly.
  using Corner = std::pair<int, int>;
  std::multimap<Corner, Corner> edges;
  for (int j = 0; j < ny(); ++j)
    for (int i = 0; i < nx(); ++i) {
      if (!cellInside(i, j)) continue;
      if (!cellInside(i, j - 1)) edges.insert({{i, j}, {i + 1, j}});
      if (!cellInside(i + 1, j)) edges.insert({{i + 1, j}, {i + 1, j + 1}});
      if (!cellInside(i, j + 1)) edges.insert({{i + 1, j + 1}, {i, j + 1}});
      if (!cellInside(i - 1, j)) edges.insert({{i, j + 1}, {i, j}});
    }
  std::vector<std::vector<Eigen::Vector2d>> outer, holes;
  while (!edges.empty()) {
    std::vector<Corner> loop;
    auto edge = edges.begin();
    const Corner start = edge->first;
    Corner current = start;
    for (;;) {
      loop.push_back(current);
      const Corner next = edge->second;
      edges.erase(edge);
      current = next;
      if (current == start) break;
      edge = edges.find(current);
      if (edge == edges.end()) break;  // cannot happen for a valid cell set
    }
    // Drop corners where the outline goes straight on.
    std::vector<Eigen::Vector2d> ring;
    const std::size_t n = loop.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Corner& prev = loop[(k + n - 1) % n];
      const Corner& here = loop[k];
      const Corner& next = loop[(k + 1) % n];
      const int dx1 = here.first - prev.first, dy1 = here.second - prev.second;
      const int dx2 = next.first - here.first, dy2 = next.second - here.second;
      if (dx1 * dy2 - dy1 * dx2 == 0) continue;
      ring.push_back(toWorld({xs[static_cast<std::size_t>(here.first)], ys[static_cast<std::size_t>(here.second)]}));
    }
    (signedArea(ring) > 0 ? outer : holes).push_back(std::move(ring));
  }
  for (auto& hole : holes) outer.push_back(std::move(hole));
  return outer;
}

double CityBuilding::footprintArea() const {
  double area = 0.0;
  for (int j = 0; j < ny(); ++j)
    for (int i = 0; i < nx(); ++i)
      if (cellInside(i, j)) area += (xs[i + 1] - xs[i]) * (ys[j + 1] - ys[j]);
  return area;
}

double CityBuilding::distanceToOutline(const Eigen::Vector2d& local) const {
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < ny(); ++j)
    for (int i = 0; i < nx(); ++i) {
      if (!cellInside(i, j)) continue;
      const Eigen::Vector2d c00(xs[i], ys[j]), c10(xs[i + 1], ys[j]), c11(xs[i + 1], ys[j + 1]),
          c01(xs[i], ys[j + 1]);
      if (!cellInside(i, j - 1)) best = std::min(best, segmentDistance(local, c00, c10));
      if (!cellInside(i + 1, j)) best = std::min(best, segmentDistance(local, c10, c11));
      if (!cellInside(i, j + 1)) best = std::min(best, segmentDistance(local, c11, c01));
      if (!cellInside(i - 1, j)) best = std::min(best, segmentDistance(local, c01, c00));
    }
  return best;
}

double CityBuilding::roofArea() const {
  const double area = footprintArea();
  if (roof_shape == RoofShape::Flat) return area;
  const double span = ridge_along_x ? ys.back() - ys.front() : xs.back() - xs.front();
  const double rise = ridge_z - roof_z.front();
  return area * std::hypot(span / 2, rise) / (span / 2);
}

double CityBuilding::roofZMax() const {
  double z = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < ny(); ++j)
    for (int i = 0; i < nx(); ++i)
      if (cellInside(i, j)) z = std::max(z, cellRoofZ(i, j));
  if (roof_shape != RoofShape::Flat) z = std::max(z, ridge_z);
  for (const auto& s : structures) z = std::max(z, s.top_z);
  return z;
}

double CityBuilding::eaveZ() const {
  double z = std::numeric_limits<double>::infinity();
  for (int j = 0; j < ny(); ++j)
    for (int i = 0; i < nx(); ++i)
      if (cellInside(i, j)) z = std::min(z, cellRoofZ(i, j));
  return z;
}

double CityBuilding::volume() const {
  double volume = 0.0;
  for (int j = 0; j < ny(); ++j)
    for (int i = 0; i < nx(); ++i)
      if (cellInside(i, j)) volume += (xs[i + 1] - xs[i]) * (ys[j + 1] - ys[j]) * (cellRoofZ(i, j) - ground_z);
  if (roof_shape != RoofShape::Flat) {
    const double along = ridge_along_x ? xs.back() - xs.front() : ys.back() - ys.front();
    const double span = ridge_along_x ? ys.back() - ys.front() : xs.back() - xs.front();
    const double rise = ridge_z - roof_z.front();
    volume += roof_shape == RoofShape::Gable
                  ? span * rise * along / 2
                  : span * rise * (along - span) / 2 + span * span * rise / 3;
  }
  for (const auto& s : structures) volume += 4 * s.half_size.x() * s.half_size.y() * (s.top_z - s.base_z);
  return volume;
}

std::string CityBuilding::roofType() const {
  if (roof_shape != RoofShape::Flat) return "slanted";
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (int j = 0; j < ny(); ++j)
    for (int i = 0; i < nx(); ++i)
      if (cellInside(i, j)) low = std::min(low, cellRoofZ(i, j)), high = std::max(high, cellRoofZ(i, j));
  return high - low > 0.5 ? "multiple" : "flat";
}

Eigen::Vector2d StreetGrid::toGrid(const Eigen::Vector2d& enu) const {
  const double c = std::cos(angle), s = std::sin(angle);
  const Eigen::Vector2d d = enu - origin;
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

Eigen::Vector2d StreetGrid::toEnu(const Eigen::Vector2d& grid) const {
  const double c = std::cos(angle), s = std::sin(angle);
  return origin + Eigen::Vector2d(c * grid.x() - s * grid.y(), s * grid.x() + c * grid.y());
}

GroundPoint City::groundAt(double x, double y) const {
  GroundPoint point;
  point.grid = streets.toGrid({x, y});
  const double u = point.grid.x(), v = point.grid.y();
  const int ku = nearestLine(streets.road_u, u), kv = nearestLine(streets.road_v, v);
  const double du = ku >= 0 ? u - streets.road_u[ku] : 1e9;
  const double dv = kv >= 0 ? v - streets.road_v[kv] : 1e9;
  const double hu = ku >= 0 ? streets.road_u_width[ku] / 2 : 0.0;
  const double hv = kv >= 0 ? streets.road_v_width[kv] / 2 : 0.0;
  const bool on_u = std::abs(du) < hu, on_v = std::abs(dv) < hv;
  if (on_u || on_v) {
    point.surface = SurfaceKind::Road;
    // In a junction the markings stop; otherwise describe the road the point lies on.
    if (on_u) {
      point.across = du, point.along = v, point.half_width = hu, point.to_junction = std::abs(dv) - hv;
    } else {
      point.across = dv, point.along = u, point.half_width = hv, point.to_junction = std::abs(du) - hu;
    }
    return point;
  }
  if (std::abs(du) < hu + streets.pavement_width || std::abs(dv) < hv + streets.pavement_width) {
    point.surface = SurfaceKind::Pavement;
    return point;
  }
  const int nu = static_cast<int>(streets.road_u.size()), nv = static_cast<int>(streets.road_v.size());
  const int i = static_cast<int>(std::upper_bound(streets.road_u.begin(), streets.road_u.end(), u) -
                                 streets.road_u.begin());
  const int j = static_cast<int>(std::upper_bound(streets.road_v.begin(), streets.road_v.end(), v) -
                                 streets.road_v.begin());
  const std::size_t index = static_cast<std::size_t>(j * (nu + 1) + i);
  point.surface = (i > 0 && j > 0 && i < nu && j < nv && index < streets.block_surface.size())
                      ? streets.block_surface[index]
                      : SurfaceKind::Grass;
  return point;
}

const CityBuilding* City::building(std::uint32_t id) const {
  if (id == 0 || id > buildings.size()) return nullptr;
  return &buildings[id - 1];
}

Eigen::Vector3d Sun::direction() const {
  const double az = azimuth_deg * M_PI / 180, el = elevation_deg * M_PI / 180;
  return {std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el)};
}

}  // namespace aerial_lift
