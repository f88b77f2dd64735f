aerial_lift_library(aerial_lift_scene
  SOURCES camera.cc class_table.cc colmap_model_binary.cc colmap_model_io.cc colmap_model_text.cc
          depth_map.cc sam_masks.cc scene.cc segmenter_protocol.cc sparse_model.cc split.cc
          # PLY lives in src/pointcloud; listed here until that module's CMake is free to edit.
          ${PROJECT_SOURCE_DIR}/src/pointcloud/ply_reader.cc
          ${PROJECT_SOURCE_DIR}/src/pointcloud/ply_writer.cc
  DEPENDS aerial_lift_core aerial_lift_pointcloud aerial_lift_geo Eigen3::Eigen
          opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d GDAL::GDAL)
