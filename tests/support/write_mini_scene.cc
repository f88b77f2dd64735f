// write_mini_scene DIR: writes the tests' mini scene (scene_builder.h) into DIR.
#include <cstdio>
#include <filesystem>

#include "aerial_lift/core/error.h"
#include "scene_builder.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_mini_scene DIR\n");
    return 2;
  }
  try {
    std::filesystem::create_directories(argv[1]);
    aerial_lift::testing::writeMiniScene(argv[1]);
  } catch (const aerial_lift::Error& e) {
    std::fprintf(stderr, "write_mini_scene: %s\n", e.what());
    return 1;
  }
  return 0;
}
