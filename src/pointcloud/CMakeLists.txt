aerial_lift_library(aerial_lift_pointcloud
  SOURCES point_chunk.cc
  DEPENDS aerial_lift_core Eigen3::Eigen)
