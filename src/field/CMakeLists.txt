aerial_lift_library(aerial_lift_field
  SOURCES adam.cc appearance_fitting.cc assignment_loss.cc checkpoint.cc contrastive_loss.cc field_renderer.cc
          field_training.cc held_out_evaluation.cc
          geometry_trainer.cc hash_grid.cc instance_prototypes.cc instance_trainer.cc label_field.cc
          label_field_optimizer.cc label_sources.cc mlp.cc narrow_product.cc occupancy_grid.cc pixel_region.cc radiance_field.cc ray_marcher.cc
          render_output.cc run.cc run_lock.cc scene_box.cc segment_sampling.cc semantic_trainer.cc spatial_split.cc
          spherical_harmonics.cc trained_fields.cc training_pixels.cc volume_rendering.cc weighted_samples.cc
  DEPENDS aerial_lift_core aerial_lift_scene aerial_lift_cluster Eigen3::Eigen TBB::tbb opencv_core opencv_imgproc)
