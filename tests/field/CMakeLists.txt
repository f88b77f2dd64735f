aerial_lift_test(field_tests
  SOURCES gradient_check_test.cc instance_prototypes_test.cc loss_gradient_test.cc segment_sampling_test.cc
          spatial_split_test.cc training_test.cc
  DEPENDS aerial_lift_field)
