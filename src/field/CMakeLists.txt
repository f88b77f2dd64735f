aerial_lift_library(aerial_lift_field
  SOURCES adam.cc appearance_fitting.cc assignment_loss.cc checkpoint.cc contrastive_loss.cc field_renderer.cc
          field_training.cc held_out_evaluation.cc
          geometry_trainer.cc hash_grid.cc instance_prototypes.cc instance_trainer.cc label_field.cc
          label_field_optimizer.cc label_sources.cc mlp.cc narrow_product.cc narrow_tiles.cc occupancy_grid.cc pixel_region.cc radiance_field.cc ray_marcher.cc
          render_output.cc run.cc run_lock.cc scene_box.cc segment_sampling.cc semantic_trainer.cc spatial_split.cc
          spherical_harmonics.cc trained_fields.cc training_pixels.cc volume_rendering.cc weighted_samples.cc
  DEPENDS aerial_lift_core aerial_lift_scene aerial_lift_cluster Eigen3::Eigen TBB::tbb opencv_core opencv_imgproc)

# The narrow products' tiles in AVX-512 where the building machine has it (the rest of the project
# stays at AVX2, see cmake/Targets.cmake): 16 lanes and 32 registers make them 2-2.6x faster there (README, Training speed).
# They compute the same sums in the same order as the AVX2 tiles, so the fields train to the same bits.
if(AERIAL_LIFT_NATIVE)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "-march=native")
  check_cxx_source_compiles("#ifndef __AVX512F__\n#error no AVX-512\n#endif\nint main() { return 0; }"
                            AERIAL_LIFT_NATIVE_AVX512)
  unset(CMAKE_REQUIRED_FLAGS)
  if(AERIAL_LIFT_NATIVE_AVX512)
    set_source_files_properties(narrow_tiles.cc PROPERTIES COMPILE_OPTIONS -mavx512f)
  endif()
endif()
