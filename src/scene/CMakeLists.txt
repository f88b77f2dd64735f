aerial_lift_library(aerial_lift_scene
  SOURCES class_table.cc
  DEPENDS aerial_lift_core aerial_lift_pointcloud aerial_lift_geo Eigen3::Eigen
          opencv_core opencv_imgproc opencv_imgcodecs GDAL::GDAL)
