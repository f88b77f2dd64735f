aerial_lift_test(cli_tests
  SOURCES info_test.cc
  DEPENDS aerial_lift_scene)
add_dependencies(cli_tests aerial_lift)
