#include "aerial_lift/analytics/roof_parts.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>

namespace aerial_lift {

// Written by hand: OpenCV's connected components join cells by value, not by the height step
// between neighbours that tells the parts apart here.
std::vector<RoofPart> roofParts(const RoofRaster& raster, const RoofPartOptions& options) {
  std::vector<int> part_of(raster.z.size(), -1);
  std::vector<RoofPart> parts;
  std::vector<float> heights;
  std::deque<std::pair<int, int>> queue;
  const double cell_area = raster.cell * raster.cell;
  for (int j0 = 0; j0 < raster.height; ++j0)
    for (int i0 = 0; i0 < raster.width; ++i0) {
      const std::size_t seed = raster.index(i0, j0);
      if (!raster.inside(seed) || part_of[seed] >= 0) continue;
      const int label = static_cast<int>(parts.size());
      part_of[seed] = label;
      queue.assign(1, {i0, j0});
      heights.clear();
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      while (!queue.empty()) {
        const auto [i, j] = queue.front();
        queue.pop_front();
        const std::size_t k = raster.index(i, j);
        heights.push_back(raster.z[k]);
        sum += raster.centre(i, j);
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int ni = i + di, nj = j + dj;
            if (ni < 0 || nj < 0 || ni >= raster.width || nj >= raster.height) continue;
            const std::size_t n = raster.index(ni, nj);
            if (!raster.inside(n) || part_of[n] >= 0 || std::abs(raster.z[n] - raster.z[k]) > options.max_step_m) continue;
            part_of[n] = label;
            queue.emplace_back(ni, nj);
          }
      }
      RoofPart part;
      part.centroid = sum / static_cast<double>(heights.size());
      part.area_m2 = static_cast<double>(heights.size()) * cell_area;
      auto middle = heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / 2);
      std::nth_element(heights.begin(), middle, heights.end());
      part.roof_z_50p = *middle;
      parts.push_back(part);
    }
  std::sort(parts.begin(), parts.end(), [](const RoofPart& a, const RoofPart& b) { return a.area_m2 > b.area_m2; });
  // The largest region is a part however small the roof (a row-house plot of 15 m²).
  if (!parts.empty())
    parts.erase(std::remove_if(parts.begin() + 1, parts.end(), [&](const RoofPart& p) { return p.area_m2 < options.min_area_m2; }),
                parts.end());
  return parts;
}

}  // namespace aerial_lift
