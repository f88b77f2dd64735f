aerial_lift_test(eval_tests
  SOURCES building_errors_test.cc confusion_matrix_test.cc image_metrics_test.cc
          panoptic_quality_test.cc
  DEPENDS aerial_lift_eval)
