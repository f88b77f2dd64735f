aerial_lift_test(cli_tests
  SOURCES info_test.cc demo_test.cc delft_test.cc
  DEPENDS aerial_lift_ingest aerial_lift_scene aerial_lift_field aerial_lift_analytics aerial_lift_geo aerial_lift_pointcloud GDAL::GDAL)
add_dependencies(cli_tests aerial_lift)
