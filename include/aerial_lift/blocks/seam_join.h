#pragma once
// Joining the blocks of a survey into one labelled cloud. Every dense point takes the labels of the
// block whose core holds it (a point outside every core, i.e. outside the field box, stays
// unlabelled). Building ids are local to each block, and a building that a seam cuts is seen in
// part by both blocks: its pieces are matched in the overlap margins. A block's piece matches the
// building that most of its points in another block's core carry there (each block is the
// authority in its own core), when they are enough points. Two pieces are one building when they
// match each other: both blocks say the building goes on across the seam. (One-sided matches are
// not joined: a block that merges two buildings next to a seam in its margin would otherwise merge
// them in its neighbour's core too.) Pieces joined through any chain are one building; buildings
// are numbered 1, 2, ... in the order of their first piece (block, then the block's id).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/blocks/block_labels.h"
#include "aerial_lift/blocks/block_plan.h"

namespace aerial_lift {

struct SeamJoinOptions {
  // A piece joins the building carrying at least this share of its points in the other block's
  // core (the share of those the other block labels, building or not) ...
  double majority = 0.5;
  // ... and at least this many of them.
  std::size_t min_points = 10;
};

struct SeamJoinStatistics {
  std::size_t pieces = 0;     // (block, id) pairs that label some point
  std::size_t buildings = 0;  // after joining
  std::size_t matches = 0;    // pairs of pieces that match each other across a seam
};

struct JoinedLabels {
  std::vector<std::uint8_t> classes;  // per point of the cloud
  std::vector<std::uint32_t> building_ids;
  std::vector<std::uint8_t> confidences;
  SeamJoinStatistics statistics;
};

// `blocks[k]` are the labels of plan.blocks[k]; `positions` the cloud's ENU points, in the order
// the labels index.
JoinedLabels joinBlockLabels(const BlockPlan& plan, const std::vector<BlockLabels>& blocks,
                             const std::vector<Eigen::Vector3d>& positions, const SeamJoinOptions& options = {});

}  // namespace aerial_lift
