# exporters/: one writer per output format.
aerial_lift_library(aerial_lift_exporters
  SOURCES src/las_writer.cc
          src/announced_point_set.cc src/ply_point_writer.cc src/draco_support.cc
          src/draco_point_writer.cc src/point_writer_registry.cc src/point_export.cc
          src/mesh_writers.cc src/ply_mesh_writer.cc src/obj_mesh_writer.cc src/draco_mesh_writer.cc
          src/building_attributes.cc src/projected_building.cc src/ogr_building_geometry.cc
          src/cityjson_writer.cc src/geojson_writer.cc src/gpkg_writer.cc src/postgis_writer.cc
          src/csv_writer.cc src/report_page.cc src/report_writer.cc
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  DEPENDS aerial_lift_core aerial_lift_pointcloud aerial_lift_geo aerial_lift_scene draco::draco)
# The building writers: polygons (geometry), GeoPackage through OGR, PostGIS through libpq.
target_link_libraries(aerial_lift_exporters PUBLIC aerial_lift_geometry GDAL::GDAL PostgreSQL::PostgreSQL)
