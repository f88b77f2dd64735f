aerial_lift_test(geometry_tests
  SOURCES polygon_test.cc polygon_validity_test.cc polygon_boolean_test.cc
  DEPENDS aerial_lift_geometry)
