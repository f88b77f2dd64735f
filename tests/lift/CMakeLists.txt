aerial_lift_test(lift_tests
  SOURCES building_id_cleanup_test.cc
  DEPENDS aerial_lift_lift)
