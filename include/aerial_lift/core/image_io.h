#pragma once
// Image files: reading sizes from headers without decoding pixels (GDAL), reading and writing
// pixels (OpenCV) with errors that name the file, and atomic writes. Colour images are RGB in
// memory (OpenCV's BGR order is confined to this file).

#include <filesystem>
#include <opencv2/core.hpp>

namespace aerial_lift {

// Width and height from the file header (PNG, JPEG, TIFF, ...).
cv::Size probeImageSize(const std::filesystem::path& path);

// 8-bit RGB.
cv::Mat3b readRgbImage(const std::filesystem::path& path);
// Single-channel images: 8-bit (class ids) or 16-bit (instance ids) as stored.
cv::Mat readSingleChannelImage(const std::filesystem::path& path, int depth);

// Writes atomically; the format follows the extension (PNG for labels and 16-bit ids).
void writeRgbImage(const std::filesystem::path& path, const cv::Mat3b& rgb);
// 8-bit RGB with alpha (PNG).
void writeRgbaImage(const std::filesystem::path& path, const cv::Mat4b& rgba);
void writeImage(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace aerial_lift
