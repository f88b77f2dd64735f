aerial_lift_test(field_tests
  SOURCES adam_test.cc appearance_test.cc gradient_check_test.cc instance_prototypes_test.cc loss_gradient_test.cc narrow_product_test.cc
          field_renderer_test.cc label_sources_test.cc pixel_region_test.cc run_lock_test.cc segment_sampling_test.cc spatial_split_test.cc training_test.cc
  DEPENDS aerial_lift_field)
add_dependencies(field_tests aerial_lift)
