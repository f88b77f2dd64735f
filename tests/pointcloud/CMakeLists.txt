aerial_lift_test(pointcloud_tests
  SOURCES las_test_files.cc las_reader_bad_input_test.cc las_reader_formats_test.cc
          las_reader_independent_test.cc las_reader_shared_test.cc ply_io_test.cc
          laz_coder_test.cc laz_pointwise_codec_test.cc laz_reader_test.cc
          laz_layered_codec_test.cc
  DEPENDS aerial_lift_pointcloud)
