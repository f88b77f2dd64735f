# The metrics (light: images, confusion matrices, PQ, building errors) ...
aerial_lift_library(aerial_lift_eval
  SOURCES building_errors.cc confusion_matrix.cc image_metrics.cc panoptic_quality.cc true_buildings.cc
  DEPENDS aerial_lift_core aerial_lift_geometry aerial_lift_geo nlohmann_json::nlohmann_json opencv_core opencv_imgproc Eigen3::Eigen TBB::tbb)
# ... and the evaluation of a scene and its run against the synthetic ground truth (`eval`).
aerial_lift_library(aerial_lift_scene_eval
  SOURCES scene_evaluation.cc seam_splits.cc
  DEPENDS aerial_lift_eval aerial_lift_blocks aerial_lift_field aerial_lift_lift aerial_lift_analytics aerial_lift_scene aerial_lift_pointcloud)
