aerial_lift_library(aerial_lift_classify
  SOURCES cloud_classification.cc ground_model.cc point_classifier.cc point_features.cc
  DEPENDS aerial_lift_analytics aerial_lift_scene aerial_lift_pointcloud aerial_lift_core aerial_lift_pcl
          opencv_core opencv_imgproc opencv_photo opencv_ml TBB::tbb Eigen3::Eigen nlohmann_json::nlohmann_json)
