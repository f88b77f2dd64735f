add_library(aerial_lift_testing STATIC draco_checks.cc external_tools.cc js_check.cc las_js_check.cc las_tiles.cc laz_test_records.cc open_mesh_reading.cc
            scene_builder.cc test_support.cc validator_tools.cc whole_files.cc)
target_include_directories(aerial_lift_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aerial_lift_testing PUBLIC aerial_lift_core aerial_lift_scene aerial_lift_pointcloud aerial_lift_field
                      OpenMeshCore GDAL::GDAL GTest::gtest)
aerial_lift_target_defaults(aerial_lift_testing)
# Where keepArtefact puts what a person should look at (screenshots).
target_compile_definitions(aerial_lift_testing PRIVATE AERIAL_LIFT_TEST_ARTEFACTS="${PROJECT_BINARY_DIR}/test-artefacts")

# Writes the mini scene (tests/support/scene_builder.h) into a folder: samples/mini_scene was made with it.
add_executable(write_mini_scene write_mini_scene.cc)
target_link_libraries(write_mini_scene PRIVATE aerial_lift_testing)
aerial_lift_target_defaults(write_mini_scene)

# The stand-in segmenter and SAM of the tests on real photos (tests/support/stand_in_labeller.cc).
add_executable(stand_in_labeller stand_in_labeller.cc)
target_link_libraries(stand_in_labeller PRIVATE aerial_lift_scene aerial_lift_core)
aerial_lift_target_defaults(stand_in_labeller)
