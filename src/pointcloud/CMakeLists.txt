aerial_lift_library(aerial_lift_pointcloud
  SOURCES box_filter.cc memory_point_source.cc point_chunk.cc ply_reader.cc ply_writer.cc
          las_extra_bytes.cc las_format.cc las_geotiff.cc las_header.cc las_reader.cc
  DEPENDS aerial_lift_core Eigen3::Eigen)
