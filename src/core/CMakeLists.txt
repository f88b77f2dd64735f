aerial_lift_library(aerial_lift_core
  SOURCES atomic_file.cc available_memory.cc binary_reader.cc error.cc image_io.cc json_file.cc parallel.cc progress.cc quantile.cc subprocess.cc
  DEPENDS nlohmann_json::nlohmann_json TBB::tbb opencv_core opencv_imgproc opencv_imgcodecs GDAL::GDAL)
