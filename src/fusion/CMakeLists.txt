aerial_lift_library(aerial_lift_fusion
  SOURCES instance_grouping.cc mask_filter.cc plan_grouping.cc photo_labels.cc rendered_depth.cc segmenter_runner.cc semantic_fusion.cc
          small_object_vote.cc view_projection.cc
  DEPENDS aerial_lift_field aerial_lift_scene aerial_lift_core Eigen3::Eigen TBB::tbb opencv_core opencv_imgproc)
