aerial_lift_library(aerial_lift_blocks
  SOURCES block_plan.cc
  DEPENDS aerial_lift_field aerial_lift_scene aerial_lift_core Eigen3::Eigen TBB::tbb)
