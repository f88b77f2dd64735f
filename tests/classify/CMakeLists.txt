aerial_lift_test(classify_tests
  SOURCES toy_city.cc ground_model_test.cc point_features_test.cc point_classifier_test.cc
  DEPENDS aerial_lift_classify)
