# exporters/: one writer per output format.
aerial_lift_library(aerial_lift_exporters
  SOURCES src/las_writer.cc
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  DEPENDS aerial_lift_core aerial_lift_pointcloud aerial_lift_geo aerial_lift_scene)
