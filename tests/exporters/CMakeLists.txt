aerial_lift_test(exporters_tests
  SOURCES las_writer_test.cc
  DEPENDS aerial_lift_exporters)
