aerial_lift_library(aerial_lift_pointcloud
  SOURCES box_filter.cc memory_point_source.cc point_chunk.cc ply_reader.cc ply_writer.cc
          las_extra_bytes.cc las_format.cc las_geotiff.cc las_header.cc las_reader.cc
          laz/arithmetic_coder.cc laz/integer_codec.cc laz/laz_items.cc laz/chunk_codec.cc
          laz/pointwise_chunk_codec.cc laz/chunk_table.cc laz/laz_record_reader.cc
          laz/laz_record_writer.cc
          laz/layered_chunk_codec.cc laz/layered_point14.cc laz/layered_followers.cc
  DEPENDS aerial_lift_core Eigen3::Eigen TBB::tbb)
