aerial_lift_test(blocks_tests
  SOURCES block_plan_test.cc
  DEPENDS aerial_lift_blocks)
add_dependencies(blocks_tests aerial_lift)
