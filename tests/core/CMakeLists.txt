aerial_lift_test(core_tests
  SOURCES atomic_file_test.cc available_memory_test.cc binary_reader_test.cc json_file_test.cc progress_test.cc
  DEPENDS aerial_lift_core)
