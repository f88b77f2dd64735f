#pragma once
// Whether a building mesh is a valid solid: OpenMesh's half-edge structure for the topology
// (2-manifold, closed: every edge shared by exactly two faces, consistently oriented), CGAL
// Polygon_mesh_processing for self-intersections, and the signed volume for the outward
// orientation.

#include <cstddef>
#include <string>

#include "aerial_lift/analytics/building.h"

namespace aerial_lift {

struct MeshCheck {
  bool valid = false;
  std::string problem;  // the first problem found; empty when valid
  std::size_t vertices = 0, edges = 0, faces = 0;
  std::size_t components = 0;
  long euler_characteristic = 0;  // V - E + F: 2 per genus-0 component (a courtyard adds a handle, -2)
  double signed_volume = 0.0;     // m³, positive when the faces point outward
  double surface_area = 0.0;      // m²
};

// Valid means: indices in range, one surface type per triangle, finite coordinates, no degenerate
// triangle, no two vertices at the same position, every triangle accepted by OpenMesh (2-manifold,
// consistent orientation), no boundary edge, no self-intersection and a positive signed volume.
MeshCheck checkMesh(const BuildingMesh& mesh);

}  // namespace aerial_lift
