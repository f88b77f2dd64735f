# geo/: frames, CRS and WKT (GeographicLib for the geodesy, GDAL/PROJ for the CRS definitions).
aerial_lift_library(aerial_lift_geo
  SOURCES src/crs.cc src/crs_transform.cc src/geoid.cc src/georeference.cc src/grid_projection.cc src/similarity.cc
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  DEPENDS aerial_lift_core Eigen3::Eigen ${GeographicLib_LIBRARIES} GDAL::GDAL TBB::tbb
          nlohmann_json::nlohmann_json)
target_include_directories(aerial_lift_geo SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})
