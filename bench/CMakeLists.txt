# bench/: benchmarks behind `aerial_lift bench ...` (figures printed, never asserted in tests).
aerial_lift_library(aerial_lift_bench
  SOURCES train_benchmark.cc train_phases.cc export_benchmark.cc query_benchmark.cc peak_memory.cc
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  DEPENDS aerial_lift_field aerial_lift_lift aerial_lift_scene aerial_lift_core aerial_lift_exporters)
