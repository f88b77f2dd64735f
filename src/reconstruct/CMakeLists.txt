aerial_lift_library(aerial_lift_reconstruct
  SOURCES colmap_runner.cc gps_alignment.cc photo_import.cc photo_metadata.cc sfm_reconstruction.cc
  DEPENDS aerial_lift_core aerial_lift_geo aerial_lift_scene exiv2lib Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs TBB::tbb)
