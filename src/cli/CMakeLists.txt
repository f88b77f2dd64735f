# The aerial_lift command: a thin CLI11 layer, one "kernel" per command, over the libraries.
add_executable(aerial_lift main.cc)
target_link_libraries(aerial_lift PRIVATE aerial_lift_scene aerial_lift_exporters CLI11::CLI11)
aerial_lift_target_defaults(aerial_lift)
