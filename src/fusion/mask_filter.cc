#include "aerial_lift/fusion/mask_filter.h"

#include <algorithm>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace {

constexpr double kNestedFraction = 0.9;  // of a mask's pixels inside the other's filled extent

// The mask with its holes filled, in the frame of its box.
cv::Mat1b filledExtent(const SamMask& mask) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.pixels.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::Mat1b filled(mask.pixels.size(), static_cast<uchar>(0));
  cv::drawContours(filled, contours, -1, cv::Scalar(255), cv::FILLED);
  return filled;
}

// Pixels of `inner` that lie inside `outer_filled` (the filled extent of `outer`).
int insideCount(const SamMask& inner, const SamMask& outer, const cv::Mat1b& outer_filled) {
  const cv::Rect overlap = inner.box & outer.box;
  if (overlap.area() == 0) return 0;
  const cv::Mat1b a = inner.pixels(overlap - inner.box.tl());
  const cv::Mat1b b = outer_filled(overlap - outer.box.tl());
  return cv::countNonZero(a & b);
}

double altitudeSpread(const SamMask& mask, const cv::Mat1b& filled, const DepthView& view) {
  std::vector<double> z;
  for (int r = 0; r < filled.rows; ++r)
    for (int c = 0; c < filled.cols; ++c) {
      if (!filled(r, c)) continue;
      const int row = r + mask.box.y, column = c + mask.box.x;
      if (view.depth(row, column) <= 0) continue;
      z.push_back(backProject(view, row * view.depth.cols + column).z());
    }
  if (z.size() < 4) return 0.0;
  std::sort(z.begin(), z.end());
  return z[static_cast<std::size_t>(0.95 * (z.size() - 1))] - z[static_cast<std::size_t>(0.05 * (z.size() - 1))];
}

}  // namespace

MaskFilterResult filterNestedMasks(const SamMaskSet& masks, const DepthView& view, double min_height) {
  const std::size_t n = masks.masks.size();
  std::vector<std::size_t> by_area(n);
  std::iota(by_area.begin(), by_area.end(), 0);
  std::sort(by_area.begin(), by_area.end(), [&](auto a, auto b) { return masks.masks[a].area < masks.masks[b].area; });
  std::vector<cv::Mat1b> filled(n);
  for (std::size_t k = 0; k < n; ++k) filled[k] = filledExtent(masks.masks[k]);
  // The smallest larger mask each mask is nested in.
  std::vector<int> parent(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const SamMask& inner = masks.masks[by_area[i]];
    for (std::size_t j = i + 1; j < n; ++j) {
      const std::size_t outer = by_area[j];
      if (masks.masks[outer].area <= inner.area) continue;
      if (insideCount(inner, masks.masks[outer], filled[outer]) >= kNestedFraction * inner.area) {
        parent[by_area[i]] = static_cast<int>(outer);
        break;
      }
    }
  }
  MaskFilterResult result;
  result.masks = masks;
  std::vector<bool> dropped(n, false);
  for (std::size_t k : by_area) {  // smallest first, so a chain of nested masks collapses upward
    if (parent[k] < 0) continue;
    const SamMask& outer = masks.masks[parent[k]];
    if (altitudeSpread(outer, filled[parent[k]], view) >= min_height) continue;
    // Part of the same building: the nested pixels join the larger mask.
    SamMask& grown = result.masks.masks[parent[k]];
    const SamMask& inner = result.masks.masks[k];
    const cv::Rect box = grown.box | inner.box;
    cv::Mat1b pixels(box.size(), static_cast<uchar>(0));
    grown.pixels.copyTo(pixels(grown.box - box.tl()));
    pixels(inner.box - box.tl()).setTo(255, inner.pixels);
    grown.box = box;
    grown.pixels = pixels;
    grown.area = cv::countNonZero(pixels);
    dropped[k] = true;
    ++result.dropped;
  }
  std::vector<SamMask> kept;
  for (std::size_t k = 0; k < n; ++k)
    if (!dropped[k]) kept.push_back(result.masks.masks[k]);
  result.masks.masks = std::move(kept);
  return result;
}

}  // namespace aerial_lift
