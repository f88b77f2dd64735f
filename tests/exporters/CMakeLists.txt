aerial_lift_test(exporters_tests
  SOURCES las_writer_test.cc
          export_test_points.cc ply_point_writer_test.cc draco_point_writer_test.cc
          point_export_test.cc mesh_writers_test.cc
          building_test_inventory.cc postgres_server.cc cityjson_writer_test.cc
          geojson_writer_test.cc gpkg_writer_test.cc postgis_writer_test.cc csv_writer_test.cc
          report_writer_test.cc building_export_errors_test.cc tiles3d_writer_test.cc viewer_writer_test.cc
          laz_copc_writer_test.cc pgpointcloud_writer_test.cc
  DEPENDS aerial_lift_exporters aerial_lift_pcl OpenMeshCore)
