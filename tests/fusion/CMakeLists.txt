aerial_lift_test(fusion_tests
  SOURCES instance_grouping_test.cc plan_grouping_test.cc segmenter_runner_test.cc semantic_fusion_test.cc small_object_vote_test.cc
  DEPENDS aerial_lift_fusion)
