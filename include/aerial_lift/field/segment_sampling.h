#pragma once
// Which supervised pixels the instance clustering looks at: the same number from every segment of
// every view (all of a segment smaller than that), so that a small building seen in one view has
// as many embeddings as a large one seen in ten. Uniform sampling leaves small buildings too few
// embeddings to form a cluster of their own.

#include <cstddef>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

namespace aerial_lift {

struct ViewPixel {
  std::size_t view;
  int pixel;  // row * width + column
};

// At most `count` pixels with id > 0 from `ids` (one segment-id map per view): the largest equal
// quota per (view, segment) whose total fits, each segment's pixels drawn at random.
std::vector<ViewPixel> segmentStratifiedPixels(const std::vector<cv::Mat1i>& ids, std::size_t count,
                                               std::mt19937_64& random);

}  // namespace aerial_lift
