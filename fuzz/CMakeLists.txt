# The readers of outside data under fuzzing (always built: the regression test of tests/fuzz uses
# them) and, with AERIAL_LIFT_FUZZ=ON, one libFuzzer target fuzz_NAME per reader (scripts/fuzz.sh).
aerial_lift_library(aerial_lift_fuzzed_readers SOURCES fuzzed_readers.cc
  DEPENDS aerial_lift_pointcloud aerial_lift_scene aerial_lift_geo aerial_lift_analytics aerial_lift_field aerial_lift_ingest
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR})

if(AERIAL_LIFT_FUZZ)
  # The reader names, from the table of fuzzedReaders() (its lines {"NAME", {files...}, ...}).
  file(READ fuzzed_readers.cc source)
  string(REGEX MATCHALL "\n *{\"[a-z_0-9]+\", {" entries "${source}")
  set(readers)
  foreach(entry IN LISTS entries)
    string(REGEX REPLACE "^\n *{\"([a-z_0-9]+)\".*" "\\1" reader "${entry}")
    list(APPEND readers ${reader})
  endforeach()
  set(targets)
  foreach(reader IN LISTS readers)
    add_executable(fuzz_${reader} fuzz_target.cc)
    target_link_libraries(fuzz_${reader} PRIVATE aerial_lift_fuzzed_readers)
    target_compile_definitions(fuzz_${reader} PRIVATE AERIAL_LIFT_FUZZED_READER="${reader}")
    target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
    aerial_lift_target_defaults(fuzz_${reader})
    list(APPEND targets fuzz_${reader})
  endforeach()
  add_custom_target(fuzz_targets DEPENDS ${targets})
endif()
