#pragma once
// The photos of a survey brought into a scene folder: every JPEG/PNG/TIFF of a folder, read with
// its EXIF, copied as it is — or, when it must be turned upright (EXIF orientation) or downscaled
// (--max-size), written anew with its EXIF carried over — and grouped by camera body, so that COLMAP
// calibrates one camera per body.

#include <filesystem>
#include <string>
#include <vector>

#include "aerial_lift/reconstruct/photo_metadata.h"

namespace aerial_lift {

struct SurveyPhoto {
  std::string name;                 // file name in the scene's images/ (as the COLMAP model names it)
  std::filesystem::path original;   // where it came from
  PhotoMetadata metadata;           // of the original
  int width = 0, height = 0;        // of the scene's copy
  std::string camera;               // camera body and image size: one COLMAP camera per distinct value
};

struct PhotoImportOptions {
  int max_size = 0;  // longest side in pixels of the copies; 0: as they are
  int jpeg_quality = 95;
};

// Errors naming the file: no photos in the folder, a photo OpenCV cannot read.
std::vector<SurveyPhoto> importPhotos(const std::filesystem::path& photos, const std::filesystem::path& scene_images,
                                      const PhotoImportOptions& options = {});

}  // namespace aerial_lift
