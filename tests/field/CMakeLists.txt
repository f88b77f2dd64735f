aerial_lift_test(field_tests
  SOURCES gradient_check_test.cc loss_gradient_test.cc training_test.cc
  DEPENDS aerial_lift_field)
