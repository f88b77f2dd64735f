#include "aerial_lift/reconstruct/photo_import.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

bool isPhoto(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  return extension == ".jpg" || extension == ".jpeg" || extension == ".png" || extension == ".tif" || extension == ".tiff";
}

std::string cameraOf(const PhotoMetadata& metadata, int width, int height) {
  char focal[32];
  std::snprintf(focal, sizeof focal, "%.2f", metadata.focal_mm);
  return (metadata.make.empty() && metadata.model.empty() ? std::string("unknown camera") : metadata.make + " " + metadata.model) +
         " " + std::to_string(width) + "x" + std::to_string(height) + " f" + focal + "mm";
}

}  // namespace

std::vector<SurveyPhoto> importPhotos(const fs::path& photos, const fs::path& scene_images, const PhotoImportOptions& options) {
  if (!fs::is_directory(photos)) throw fileError(photos, "is not a folder of photos");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(photos))
    if (entry.is_regular_file() && isPhoto(entry.path())) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw fileError(photos, "holds no photos (.jpg, .jpeg, .png, .tif)");
  fs::create_directories(scene_images);

  std::vector<SurveyPhoto> imported(files.size());
  for (std::size_t k = 0; k < files.size(); ++k) {
    imported[k].original = files[k];
    imported[k].name = files[k].filename().string();
    imported[k].metadata = readPhotoMetadata(files[k]);
  }
  Progress progress("import photos", files.size(), "photos");
  tbb::parallel_for(std::size_t{0}, files.size(), [&](std::size_t k) {
    SurveyPhoto& photo = imported[k];
    // OpenCV turns the pixels upright by the EXIF orientation as it reads them.
    const cv::Mat pixels = cv::imread(photo.original.string(), cv::IMREAD_COLOR);
    if (pixels.empty()) throw fileError(photo.original, "cannot be read as an image");
    const int longest = std::max(pixels.cols, pixels.rows);
    const double factor = options.max_size > 0 && longest > options.max_size ? double(options.max_size) / longest : 1.0;
    const fs::path copy = scene_images / photo.name;
    if (factor == 1.0 && photo.metadata.orientation == 1) {
      fs::copy_file(photo.original, copy, fs::copy_options::overwrite_existing);
      photo.width = pixels.cols, photo.height = pixels.rows;
    } else {
      cv::Mat resized;
      if (factor < 1.0)
        cv::resize(pixels, resized, cv::Size(static_cast<int>(std::lround(pixels.cols * factor)),
                                             static_cast<int>(std::lround(pixels.rows * factor))), 0, 0, cv::INTER_AREA);
      else
        resized = pixels;
      if (!cv::imwrite(copy.string(), resized, {cv::IMWRITE_JPEG_QUALITY, options.jpeg_quality}))
        throw fileError(copy, "cannot be written");
      copyPhotoMetadata(photo.original, copy, resized.cols, resized.rows);
      photo.width = resized.cols, photo.height = resized.rows;
    }
    photo.camera = cameraOf(photo.metadata, photo.width, photo.height);
    progress.advance();
  });
  progress.finish();
  return imported;
}

}  // namespace aerial_lift
