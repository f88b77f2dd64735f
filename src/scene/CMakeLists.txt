aerial_lift_library(aerial_lift_scene
  SOURCES camera.cc class_table.cc colmap_model_binary.cc colmap_model_io.cc colmap_model_text.cc
          camera_set.cc depth_map.cc sam_masks.cc scene.cc segmenter_protocol.cc sparse_depth.cc sparse_model.cc split.cc
  DEPENDS aerial_lift_core aerial_lift_pointcloud aerial_lift_geo Eigen3::Eigen
          opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d GDAL::GDAL)
