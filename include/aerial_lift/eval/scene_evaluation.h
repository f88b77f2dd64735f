#pragma once
// `aerial_lift eval`: measures a run against a synthetic scene's ground truth (gt/) as the paper
// measures itself on UrbanBIS, and scores the raw input labels the same way so every stage is
// compared with its inputs:
//   raw labels   2-D per-class IoU and mIoU of labels/semantic; PQ^scene of the raw SAM masks
//                (each mask an instance, restricted to the pixels the raw labels call building)
//   fields       PSNR, SSIM, depth error of the rendered test views; 2-D mIoU of the semantic
//                field; PQ^scene of the instance field
//   points       3-D mIoU over the dense points and per-point building PQ (after `query`); with
//                a block plan, the true buildings its seams cross and how many are split (seam_splits.h)
//   buildings    footprint IoU, height and area errors of the inventory (after `analyse`)
// Everything is computed over the test views (and, for raw labels, also over all views).

#include <nlohmann/json.hpp>

namespace aerial_lift {

class Scene;
class Run;
struct BlockPlan;

// `run` may be null (raw labels only). Sections whose inputs do not exist yet are left out.
// `seams`: the block plan whose seams the points section checks (null: none).
nlohmann::json evaluateScene(const Scene& scene, const Run* run, const BlockPlan* seams = nullptr);

}  // namespace aerial_lift
