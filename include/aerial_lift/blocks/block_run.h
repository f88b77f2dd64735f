#pragma once
// The work of one block of a survey in blocks (block_plan.h) and the join that ends it. A block is
// a run folder of its own, RUN/blocks/<id>/ (field/run.h): the scene restricted to the block's
// photos, the block's box as field box, the run's seed plus the block id, and — in a plan of more
// than one block — fields that learn only the pixels whose surface lies in the box
// (pixel_region.h). Every stage runs in it as in a whole run and resumes the same way; its last
// step is the block query (RUN/blocks/<id>/points/labels.bin, stage "block" done). The join labels
// the whole cloud from the blocks (seam_join.h) and finishes the run's query stage as `query` does.

#include <filesystem>
#include <string>

#include "aerial_lift/blocks/block_plan.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/lift/point_query.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {

std::filesystem::path blockRunFolder(const Run& run, int block_id);

// The scene with only the block's photos.
Scene blockScene(const Scene& scene, const Block& block);
// Opens or creates the block's run folder.
Run openBlockRun(const Run& run, const Scene& block_scene, const BlockPlan& plan, const Block& block);

// Labels the scene's dense points in the block's box with the block's fields (semantic stage done).
QueryStatistics queryBlock(const Scene& block_scene, Run& block_run, const Block& block);
std::filesystem::path blockLabelsPath(const Run& block_run);

// What a block's folder says of it: done, not started, interrupted (the stage it was in) or failed
// (the error recorded when it was last run).
struct BlockStatus {
  bool done = false;
  std::string text;
};
BlockStatus blockStatus(const Run& run, int block_id);
// Records why the block's work stopped (a failed block is re-run as a whole next time, resuming
// its finished stages).
void recordBlockFailure(const Run& run, int block_id, const std::string& message);

struct BlockJoinStatistics {
  QueryStatistics query;
  std::size_t building_pieces = 0;  // the blocks' own buildings
  std::size_t buildings = 0;        // joined
};
// Every block done: the whole cloud labelled from them, building ids joined across the seams, then
// cleaned (or taken from the run's footprints) and written as the run's query stage.
BlockJoinStatistics joinBlocks(const Scene& scene, Run& run, const BlockPlan& plan);

}  // namespace aerial_lift
