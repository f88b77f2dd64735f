aerial_lift_test(ingest_tests
  SOURCES las_class_map_test.cc classified_tiles_test.cc footprint_reader_test.cc
  DEPENDS aerial_lift_ingest aerial_lift_geometry GDAL::GDAL)
