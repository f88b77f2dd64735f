aerial_lift_test(cli_tests
  SOURCES info_test.cc classify_test.cc demo_test.cc delft_test.cc toledo_process_test.cc bench_test.cc blocks_process_test.cc
          crash_safety_test.cc full_disk_test.cc viewer_test.cc
  DEPENDS aerial_lift_ingest aerial_lift_scene aerial_lift_field aerial_lift_analytics aerial_lift_geo aerial_lift_pointcloud GDAL::GDAL)
add_dependencies(cli_tests aerial_lift)
add_dependencies(cli_tests stand_in_labeller)
target_compile_definitions(cli_tests PRIVATE STAND_IN_LABELLER="$<TARGET_FILE:stand_in_labeller>")
