aerial_lift_library(aerial_lift_ingest
  SOURCES classified_tiles.cc footprint_reader.cc las_class_map.cc
  DEPENDS aerial_lift_core aerial_lift_geo aerial_lift_geometry aerial_lift_pointcloud aerial_lift_scene GDAL::GDAL Eigen3::Eigen)
