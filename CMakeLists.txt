# aerial_lift: multi-view aerial photogrammetry of a city -> semantic and building-instance fields
# -> georeferenced GIS deliverables.  See README.md and ../shared/DESIGN.md.
cmake_minimum_required(VERSION 3.22)
project(aerial_lift VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AERIAL_LIFT_NATIVE "Optimise for the building machine's CPU (-march=native)" ON)
option(AERIAL_LIFT_BUILD_TESTS "Build the GoogleTest suite" ON)

include(cmake/Dependencies.cmake)
include(cmake/Targets.cmake)
include(cmake/Sanitizers.cmake)

add_subdirectory(geo)
add_subdirectory(src)
add_subdirectory(exporters)
add_subdirectory(samples)
add_subdirectory(src/cli)
add_subdirectory(bench)
add_subdirectory(fuzz)

if(AERIAL_LIFT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
