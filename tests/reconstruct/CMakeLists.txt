aerial_lift_test(reconstruct_tests
  SOURCES gps_alignment_test.cc photo_metadata_test.cc photo_import_test.cc reconstruct_test.cc
  DEPENDS aerial_lift_reconstruct aerial_lift_scene)
# The end-to-end test runs the aerial_lift executable.
add_dependencies(reconstruct_tests aerial_lift)
