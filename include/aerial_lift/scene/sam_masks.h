#pragma once
// SAM instance masks of one view, from either form the scene folder allows: a 16-bit PNG of
// instance ids (0 = no mask; one mask per id), or the SAM automatic mask generator's JSON list of
// COCO-RLE masks (masks may overlap and nest). Each mask is kept cropped to its bounding box, so a
// view with hundreds of masks stays small.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace aerial_lift {

struct SamMask {
  cv::Rect box;       // bounding box in the view
  cv::Mat1b pixels;   // box-sized, 255 inside the mask
  int area = 0;       // pixels inside
  float score = 1.0f;  // predicted_iou of SAM, 1 for PNG masks
};

struct SamMaskSet {
  cv::Size size;
  std::vector<SamMask> masks;

  // One id per pixel (1-based mask index, 0 = none), larger masks painted first so that a nested
  // mask stays visible inside the one that contains it.
  cv::Mat1w toIdMap() const;
};

SamMaskSet readSamMasks(const std::filesystem::path& path);
SamMaskSet samMasksFromIdMap(const cv::Mat1w& ids);
SamMaskSet readSamMaskPng(const std::filesystem::path& path);
SamMaskSet readSamMaskJson(const std::filesystem::path& path);

// COCO run-length encoding (column-major runs starting with background), as SAM writes it: the
// compressed string form of pycocotools and the plain list of counts. Written by hand: no C/C++
// COCO API is packaged for Debian.
cv::Mat1b decodeCocoRle(const std::string& compressed_counts, int height, int width);
cv::Mat1b decodeCocoRle(const std::vector<std::uint32_t>& counts, int height, int width);
std::string encodeCocoRle(const cv::Mat1b& mask);

}  // namespace aerial_lift
