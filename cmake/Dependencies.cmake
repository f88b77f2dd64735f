# Every dependency is a Debian 12 package (scripts/install-deps.sh installs them).
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs ml photo)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(GDAL REQUIRED)
find_package(PostgreSQL REQUIRED)
find_package(draco REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(exiv2 REQUIRED CONFIG)
# OpenMesh's own config: CGAL ships a FindOpenMesh module that would shadow it.
find_package(OpenMesh CONFIG REQUIRED)
# MPI spreads the blocks of a survey over processes (src/distributed); PCL's config pulls VTK,
# which also needs MPI's C bindings to be found first.
find_package(MPI REQUIRED COMPONENTS C)
find_package(PCL 1.12 REQUIRED COMPONENTS common io kdtree search segmentation sample_consensus filters)
find_package(CGAL REQUIRED)
find_package(nanoflann REQUIRED)
# glTF 2.0 (the gltf and 3dtiles exports, the viewer's buildings) and the viewer's web server.
find_package(TinyGLTF CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
if(AERIAL_LIFT_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()

# PCL 1.13 exports plain variables; wrap them in one imported target with SYSTEM includes so that
# its headers do not trigger our -Wall -Wextra.
if(NOT TARGET aerial_lift_pcl)
  add_library(aerial_lift_pcl INTERFACE)
  target_include_directories(aerial_lift_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
  target_link_libraries(aerial_lift_pcl INTERFACE ${PCL_LIBRARIES})
  target_compile_definitions(aerial_lift_pcl INTERFACE ${PCL_DEFINITIONS})
endif()
