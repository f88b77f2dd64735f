#include "aerial_lift/lift/raw_point_labels.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "aerial_lift/core/progress.h"
#include "aerial_lift/fusion/view_projection.h"
#include "aerial_lift/pointcloud/point_chunk.h"
#include "aerial_lift/pointcloud/point_source.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {

std::vector<std::uint8_t> rawPointLabels(const Scene& scene, PointSource& points) {
  const PointChunk cloud = readAllPoints(points);
  const int classes = scene.classes().count();
  std::vector<std::uint16_t> votes(cloud.size() * static_cast<std::size_t>(classes), 0);
  Progress progress("raw labels on points", scene.views().size(), "views");
  for (const View& view : scene.views()) {
    const cv::Mat1b labels = scene.loadSemantic(view);
    progress.advance();
    if (labels.empty()) continue;
    const DepthView depth{&view, nullptr, scene.loadDepth(view)};
    tbb::parallel_for(std::size_t(0), cloud.size(), [&](std::size_t i) {
      Projection at;
      const bool seen = depth.depth.empty() ? project(view, cloud.positions[i], at)
                                            : projectVisible(depth, cloud.positions[i], at);
      if (!seen) return;
      const int label = labels(at.row, at.column);
      if (label > 0 && label < classes) {
        std::uint16_t& count = votes[i * static_cast<std::size_t>(classes) + static_cast<std::size_t>(label)];
        count = static_cast<std::uint16_t>(std::min<int>(count + 1, 0xffff));
      }
    });
  }
  std::vector<std::uint8_t> raw(cloud.size(), 0);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto first = votes.begin() + static_cast<std::ptrdiff_t>(i * static_cast<std::size_t>(classes));
    const auto best = std::max_element(first, first + classes);
    if (*best > 0) raw[i] = static_cast<std::uint8_t>(best - first);
  }
  return raw;
}

}  // namespace aerial_lift
