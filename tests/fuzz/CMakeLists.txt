aerial_lift_test(fuzz_tests
  SOURCES fuzz_regressions_test.cc
  DEPENDS aerial_lift_fuzzed_readers)
