aerial_lift_library(aerial_lift_blocks
  SOURCES block_labels.cc block_plan.cc block_run.cc seam_join.cc
  DEPENDS aerial_lift_lift aerial_lift_field aerial_lift_scene aerial_lift_pointcloud aerial_lift_core Eigen3::Eigen TBB::tbb)
