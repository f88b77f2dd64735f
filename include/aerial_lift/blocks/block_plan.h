#pragma once
// The survey in blocks, as Mega-NeRF and Block-NeRF split a city: the field box's ground plan cut
// into a grid of blocks. Each block has its core (the grid cell: the cores tile the field box
// without overlap, and a dense point belongs to the block whose core holds it), its box (the core
// grown by an overlap margin in x and y, clipped to the field box, full height: where its field
// lives and its rays are clipped) and the photos whose rays cross its box (their depth and labels go
// with them). One block is the whole field box with every training photo: the single
// field of a run without blocks.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "aerial_lift/field/scene_box.h"

namespace aerial_lift {

class Scene;

struct BlockPlanOptions {
  bool operator==(const BlockPlanOptions& other) const {
    return block_size == other.block_size && max_photos == other.max_photos && margin == other.margin;
  }
  double block_size = 0;  // metres along x and y of a core (the cells are square or nearly); 0: one block
  int max_photos = 0;     // cut finer until no block has more photos than this (0: no limit), down
                          // to 50 m blocks and at most 1 024 of them
  double margin = -1;     // metres the box adds on every side of the core; < 0: a tenth of the core's shorter side
};

struct Block {
  int id = 0;  // row * columns + column
  int column = 0, row = 0;
  SceneBox core, box;
  std::vector<std::string> photos;       // training photos whose rays cross `box`, in the scene's order
  std::vector<std::string> test_photos;  // held-out photos that do (the block's held-out figures)
};

struct BlockPlan {
  BlockPlanOptions options;  // what it was planned with
  SceneBox field_box;
  int columns = 1, rows = 1;
  double margin = 0;  // metres
  std::vector<Block> blocks;
  // Blocks that still have more than max_photos photos when the grid could not be cut finer.
  std::vector<int> over_photo_limit;

  // The block whose core holds the ground-plan point (cores are half-open, the last row and column
  // closed); -1 outside the field box.
  int coreBlockAt(double x, double y) const;

  nlohmann::json toJson() const;
  static BlockPlan fromJson(const nlohmann::json& json);
};

// Error on a negative size or photo count.
void validateBlockPlanOptions(const BlockPlanOptions& options);

// The plan for the scene's photos over `field_box` (a run's box); validates the options. The photo
// limit counts training photos.
BlockPlan planBlocks(const Scene& scene, const SceneBox& field_box, const BlockPlanOptions& options);

// RUN/blocks.json.
std::filesystem::path blockPlanPath(const std::filesystem::path& run_folder);
// A plan file read back; Error naming it when missing or malformed.
BlockPlan readBlockPlan(const std::filesystem::path& file);

}  // namespace aerial_lift
