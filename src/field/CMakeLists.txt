aerial_lift_library(aerial_lift_field
  SOURCES adam.cc checkpoint.cc geometry_trainer.cc hash_grid.cc mlp.cc occupancy_grid.cc radiance_field.cc
          ray_marcher.cc scene_box.cc spherical_harmonics.cc training_pixels.cc volume_rendering.cc
  DEPENDS aerial_lift_core aerial_lift_scene Eigen3::Eigen TBB::tbb opencv_core)
