aerial_lift_test(densify_tests
  SOURCES depth_map_fusion_test.cc
  DEPENDS aerial_lift_densify)
add_dependencies(densify_tests aerial_lift)
