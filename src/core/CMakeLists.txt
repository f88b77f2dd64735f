aerial_lift_library(aerial_lift_core
  SOURCES atomic_file.cc binary_reader.cc error.cc json_file.cc parallel.cc progress.cc
  DEPENDS nlohmann_json::nlohmann_json TBB::tbb opencv_core)
