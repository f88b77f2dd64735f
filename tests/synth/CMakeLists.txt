aerial_lift_test(synth_tests
  SOURCES ray_tracer_test.cc city_test.cc label_noise_test.cc synth_scene_test.cc synth_segment_test.cc
          tiny_scene.cc
  DEPENDS aerial_lift_synth aerial_lift_scene)
add_dependencies(synth_tests aerial_lift)
