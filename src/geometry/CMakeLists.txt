aerial_lift_library(aerial_lift_geometry
  SOURCES cgal_polygon.cc polygon.cc polygon_boolean.cc polygon_validity.cc
  DEPENDS aerial_lift_core Eigen3::Eigen CGAL::CGAL)
