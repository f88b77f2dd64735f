# Helpers that give every project target the same warnings and optimisation flags.

function(aerial_lift_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(AERIAL_LIFT_NATIVE)
    # AVX-512 stays off: GCC 12's AVX-512 intrinsics raise false -Wmaybe-uninitialized warnings
    # in Eigen code (GCC PR 105593), and on the AMD Zen 4 machines we run on Eigen gains little from
    # it. The one exception is the MLPs' narrow products (src/field/CMakeLists.txt).
    target_compile_options(${target} PRIVATE -march=native -mno-avx512f)
  endif()
  target_compile_definitions(${target} PRIVATE AERIAL_LIFT_VERSION="${PROJECT_VERSION}")
endfunction()

# aerial_lift_library(NAME SOURCES ... DEPENDS ...): a static library of the project whose public
# headers live under include/ (or the module's own include/ folder).
function(aerial_lift_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;INCLUDE" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  if(ARG_INCLUDE)
    target_include_directories(${name} PUBLIC ${ARG_INCLUDE})
  else()
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  endif()
  target_link_libraries(${name} PUBLIC ${ARG_DEPENDS})
  aerial_lift_target_defaults(${name})
endfunction()

# aerial_lift_test(NAME SOURCES ... DEPENDS ...): one GoogleTest executable registered with CTest;
# tests run from the repository root so that ../shared/ resolves as documented.
function(aerial_lift_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} aerial_lift_testing GTest::gtest_main)
  aerial_lift_target_defaults(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "AERIAL_LIFT_BIN=$<TARGET_FILE:aerial_lift>")
endfunction()
