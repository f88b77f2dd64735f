#pragma once
// Writes a small but complete and valid scene folder (DESIGN.md §2) for tests: two cameras
// (PINHOLE and SIMPLE_RADIAL), three nadir images over flat ground with tracks, depth maps,
// semantic labels, SAM masks (one view as 16-bit PNG, one as COCO-RLE JSON), a dense cloud and a
// georeference. Tests then break one file at a time.

#include <filesystem>

#include "aerial_lift/scene/sparse_model.h"

namespace aerial_lift::testing {

constexpr int kMiniWidth = 32;
constexpr int kMiniHeight = 24;

// The model written by writeMiniScene (cameras, images, points).
SparseModel miniSceneModel();
void writeMiniScene(const std::filesystem::path& root);

}  // namespace aerial_lift::testing
