aerial_lift_test(geo_tests
  SOURCES crs_test.cc crs_transform_test.cc georeference_test.cc
          similarity_test.cc
  DEPENDS aerial_lift_geo)
