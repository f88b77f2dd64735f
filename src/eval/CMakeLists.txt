aerial_lift_library(aerial_lift_eval
  SOURCES building_errors.cc confusion_matrix.cc image_metrics.cc panoptic_quality.cc
  DEPENDS aerial_lift_core aerial_lift_geometry opencv_core opencv_imgproc Eigen3::Eigen TBB::tbb)
