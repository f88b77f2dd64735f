# The aerial_lift command: a thin CLI11 layer over the libraries. Every command_<name>.cc is one
# command "kernel" that registers itself (see command.h), so adding a command adds one file.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/command_*.cc)
add_executable(aerial_lift main.cc aligned_heap.cc field_stages.cc self_path.cc run_export.cc run_inventory.cc run_viewer.cc folder_server.cc stage_clock.cc ${command_sources})
target_link_libraries(aerial_lift PRIVATE aerial_lift_classify aerial_lift_blocks aerial_lift_distributed aerial_lift_densify aerial_lift_reconstruct aerial_lift_scene aerial_lift_field aerial_lift_scene_eval aerial_lift_fusion aerial_lift_lift aerial_lift_bench aerial_lift_exporters aerial_lift_synth aerial_lift_analytics CLI11::CLI11 PkgConfig::HTTPLIB)
aerial_lift_target_defaults(aerial_lift)
