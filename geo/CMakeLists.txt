# geo/: frames, CRS and WKT (GeographicLib for the geodesy).
aerial_lift_library(aerial_lift_geo
  SOURCES src/crs.cc
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  DEPENDS aerial_lift_core Eigen3::Eigen ${GeographicLib_LIBRARIES} GDAL::GDAL)
target_include_directories(aerial_lift_geo SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})
