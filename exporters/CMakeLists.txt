# exporters/: one writer per output format.
aerial_lift_library(aerial_lift_exporters
  SOURCES src/las_writer.cc src/copc_octree.cc src/copc_point_data.cc
          src/announced_point_set.cc src/ply_point_writer.cc src/draco_support.cc
          src/draco_point_writer.cc src/point_writer_registry.cc src/point_export.cc
          src/mesh_writers.cc src/ply_mesh_writer.cc src/obj_mesh_writer.cc src/draco_mesh_writer.cc
          src/building_attributes.cc src/projected_building.cc src/ogr_building_geometry.cc
          src/cityjson_writer.cc src/geojson_writer.cc src/gpkg_writer.cc src/postgis_writer.cc
          src/csv_writer.cc src/report_page.cc src/report_writer.cc src/postgres_connection.cc
          src/pgpointcloud_writer.cc
          src/gltf_writer.cc src/tiles3d_writer.cc src/top_view.cc src/viewer_writer.cc
          ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  DEPENDS aerial_lift_core aerial_lift_pointcloud aerial_lift_geo aerial_lift_scene draco::draco)
# The building writers: polygons (geometry), GeoPackage through OGR, PostGIS through libpq.
target_link_libraries(aerial_lift_exporters PUBLIC aerial_lift_geometry GDAL::GDAL PostgreSQL::PostgreSQL
                      PRIVATE TinyGLTF::TinyGLTF)
target_include_directories(aerial_lift_exporters PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

# The viewer's page (viewer/) and three.js (npm, viewer/package.json) inside the executable.
include(${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake)
set(three ${CMAKE_CURRENT_SOURCE_DIR}/viewer/node_modules/three)
aerial_lift_embed_files(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc FILES
  "index.html=${CMAKE_CURRENT_SOURCE_DIR}/viewer/index.html"
  "viewer.js=${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js"
  "lib/three.module.js=${three}/build/three.module.js"
  "lib/three.core.js=${three}/build/three.core.js"
  "lib/three.LICENSE=${three}/LICENSE"
  "lib/jsm/controls/OrbitControls.js=${three}/examples/jsm/controls/OrbitControls.js"
  "lib/jsm/loaders/GLTFLoader.js=${three}/examples/jsm/loaders/GLTFLoader.js"
  "lib/jsm/utils/BufferGeometryUtils.js=${three}/examples/jsm/utils/BufferGeometryUtils.js"
  "lib/jsm/utils/SkeletonUtils.js=${three}/examples/jsm/utils/SkeletonUtils.js")
