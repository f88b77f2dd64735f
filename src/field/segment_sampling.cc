#include "aerial_lift/field/segment_sampling.h"

#include <algorithm>
#include <unordered_map>

namespace aerial_lift {
namespace {

// The largest q with sum(min(size, q)) <= count over the sizes (ascending).
std::size_t equalQuota(const std::vector<std::size_t>& ascending_sizes, std::size_t count) {
  std::size_t below = 0;  // pixels of the segments smaller than the quota, all taken
  for (std::size_t k = 0; k < ascending_sizes.size(); ++k) {
    const std::size_t rest = ascending_sizes.size() - k;
    const std::size_t fitting = count > below ? (count - below) / rest : 0;
    if (fitting < ascending_sizes[k]) return fitting;
    below += ascending_sizes[k];
  }
  return ascending_sizes.empty() ? 0 : ascending_sizes.back();
}

}  // namespace

std::vector<ViewPixel> segmentStratifiedPixels(const std::vector<cv::Mat1i>& ids, std::size_t count,
                                               std::mt19937_64& random) {
  std::vector<std::vector<int>> segments;  // pixels of each (view, segment)
  std::vector<std::size_t> segment_view;
  for (std::size_t v = 0; v < ids.size(); ++v) {
    std::unordered_map<int, std::size_t> index;
    const cv::Mat1i& view_ids = ids[v];
    for (int p = 0; p < static_cast<int>(view_ids.total()); ++p) {
      const int id = view_ids(p / view_ids.cols, p % view_ids.cols);
      if (id <= 0) continue;
      const auto [it, added] = index.emplace(id, segments.size());
      if (added) segments.emplace_back(), segment_view.push_back(v);
      segments[it->second].push_back(p);
    }
  }
  std::vector<std::size_t> sizes;
  for (const auto& pixels : segments) sizes.push_back(pixels.size());
  std::sort(sizes.begin(), sizes.end());
  const std::size_t quota = equalQuota(sizes, count);
  std::vector<ViewPixel> chosen;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    std::vector<int>& pixels = segments[s];
    std::shuffle(pixels.begin(), pixels.end(), random);
    for (std::size_t k = 0; k < std::min(quota, pixels.size()); ++k) chosen.push_back({segment_view[s], pixels[k]});
  }
  return chosen;
}

}  // namespace aerial_lift
