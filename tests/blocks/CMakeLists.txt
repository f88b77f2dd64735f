aerial_lift_test(blocks_tests
  SOURCES block_plan_test.cc seam_join_test.cc
  DEPENDS aerial_lift_blocks aerial_lift_scene_eval)
add_dependencies(blocks_tests aerial_lift)
