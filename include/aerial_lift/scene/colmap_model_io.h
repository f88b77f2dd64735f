#pragma once
// Reading and writing COLMAP sparse models (cameras, images, points3D) in COLMAP's text and binary
// formats, with validation whose errors name the file and the problem.

#include <filesystem>

#include "aerial_lift/scene/sparse_model.h"

namespace aerial_lift {

enum class ColmapFormat { Text, Binary };

// Which format the folder holds (binary when cameras.bin, images.bin and points3D.bin exist, text
// when the three .txt files do); an Error naming the first missing file otherwise.
ColmapFormat detectColmapFormat(const std::filesystem::path& folder);

// Reads and validates the model in `folder` (format detected).
SparseModel readSparseModel(const std::filesystem::path& folder);
SparseModel readSparseModelText(const std::filesystem::path& folder);
SparseModel readSparseModelBinary(const std::filesystem::path& folder);

// Consistency checks: a non-empty model, cameras valid, every image's camera present, finite
// poses, every track element pointing at an existing image and observation. Errors name the file.
void validateSparseModel(const SparseModel& model, const std::filesystem::path& folder,
                         ColmapFormat format);

// Writes cameras.txt, images.txt and points3D.txt (atomically, each).
void writeSparseModelText(const SparseModel& model, const std::filesystem::path& folder);

}  // namespace aerial_lift
