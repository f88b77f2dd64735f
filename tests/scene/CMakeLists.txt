aerial_lift_test(scene_tests
  SOURCES camera_test.cc colmap_model_test.cc depth_map_test.cc sam_masks_test.cc
          scene_test.cc sparse_depth_test.cc
  DEPENDS aerial_lift_scene)
add_dependencies(scene_tests aerial_lift)
