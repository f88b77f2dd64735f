#pragma once
// A building's footprint from the XY of its points: the CGAL 2-D alpha shape at a radius set by
// the point spacing (outer rings and courtyards, several parts where the building has them),
// simplified without changing its topology and, where the outline is near-rectilinear,
// regularised with CGAL Shape_regularization and its edges fitted to the outermost points. The result is always valid (isValid), outer rings
// counter-clockwise, holes clockwise, and no two rings touch.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

struct FootprintOptions {
  // Alpha-shape radius as a multiple of the point spacing (CGAL's alpha is its square), at least
  // min_alpha_radius_m. Larger closes gaps in sparse roofs; smaller keeps concave corners sharper
  // (a reflex corner is cut by a chamfer with legs of about 1.4 radii before regularisation).
  double alpha_scale = 2.0;
  double min_alpha_radius_m = 0.5;
  // Points with fewer than isolated_neighbours others within 2 spacings are dropped first (MVS
  // outliers off the walls would otherwise pull spikes out of the outline).
  std::size_t isolated_neighbours = 3;
  // Topology-preserving simplification tolerance: simplification_scale spacings, at least
  // min_simplification_m metres.
  double simplification_scale = 0.5;
  double min_simplification_m = 0.2;
  // A part is regularised when at least rectilinear_share of its boundary length runs within
  // regularisation_angle_deg of its dominant direction or the perpendicular; parallel
  // consecutive edges closer than regularisation_offset_scale spacings become one edge. The
  // regularised part is kept only if valid and its IoU with the simplified part is at least
  // regularisation_min_iou.
  double regularisation_angle_deg = 12.0;
  double rectilinear_share = 0.75;
  double regularisation_offset_scale = 1.0;
  double regularisation_min_iou = 0.9;
  // A regularised part's edges then move onto the building's outermost points: each edge to the
  // edge_fit_percentile of the outward offsets of the points within edge_fit_band_scale spacings
  // of it (when it has at least edge_fit_min_points), by at most that band. The alpha shape runs
  // through the outermost samples, up to a spacing inside the walls.
  double edge_fit_percentile = 90.0;
  double edge_fit_band_scale = 1.5;
  std::size_t edge_fit_min_points = 5;
  // Fragments: parts smaller than min_part_area_m2 or holding fewer than min_part_points points,
  // and holes smaller than min_hole_area_m2 (gaps in the MVS cloud rather than courtyards), are
  // dropped.
  double min_part_area_m2 = 10.0;
  std::size_t min_part_points = 10;
  double min_hole_area_m2 = 12.0;
  // Rings closer than this are pushed apart by moving the vertex into its own ring, so that the
  // extruded meshes stay 2-manifold.
  double ring_gap_m = 0.05;
};

// The typical XY distance between neighbouring points: the median over the points of the mean
// distance to their k nearest neighbours. 0 for fewer than two points.
double pointSpacing(const std::vector<Eigen::Vector2d>& points, std::size_t k = 6);

// Empty when no part survives the fragment filters.
MultiPolygon extractFootprint(const std::vector<Eigen::Vector2d>& points, double spacing,
                              const FootprintOptions& options = {});

}  // namespace aerial_lift
