aerial_lift_test(analytics_tests
  SOURCES sampled_buildings.cc building_heights_test.cc building_id_cleanup_test.cc continuous_roofs_test.cc footprint_test.cc roof_planes_test.cc
          mesh_validation_test.cc lod_meshes_test.cc building_analysis_test.cc building_quality_test.cc inventory_io_test.cc roof_parts_test.cc roof_pieces_test.cc
          survey_area_test.cc
          synthetic_city.cc synthetic_city_test.cc
  DEPENDS aerial_lift_analytics aerial_lift_eval aerial_lift_scene aerial_lift_pointcloud aerial_lift_geometry aerial_lift_geo)
# The end-to-end test generates its city with the aerial_lift executable.
add_dependencies(analytics_tests aerial_lift)
