#include "aerial_lift/field/spatial_split.h"

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "aerial_lift/core/error.h"

namespace aerial_lift {

std::vector<int> splitGroupsSpatially(const std::vector<Eigen::Vector2d>& xy, const std::vector<int>& groups,
                                      double cell_m, int min_points) {
  if (xy.size() != groups.size()) throw Error("spatial split: points and groups differ in count");
  if (!(cell_m > 0)) throw Error("spatial split: the cell size must be positive");
  std::map<int, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < groups.size(); ++i)
    if (groups[i] >= 0) members[groups[i]].push_back(i);
  std::vector<int> labels(xy.size(), -1);
  int next = 0;
  for (const auto& [group, points] : members) {
    // Occupied cells of the group's ground plan, grown by one cell, then OpenCV's 8-connected
    // components: the pieces of the group.
    Eigen::AlignedBox2d bounds;
    for (std::size_t i : points) bounds.extend(xy[i]);
    const Eigen::Vector2d origin = bounds.min() - Eigen::Vector2d::Constant(cell_m);
    auto cell = [&](std::size_t i) {
      const Eigen::Vector2d c = (xy[i] - origin) / cell_m;
      return cv::Point(static_cast<int>(c.x()), static_cast<int>(c.y()));
    };
    const Eigen::Vector2d size = bounds.sizes() / cell_m;
    cv::Mat1b occupied(static_cast<int>(size.y()) + 3, static_cast<int>(size.x()) + 3, uchar(0));
    for (std::size_t i : points) occupied(cell(i)) = 255;
    cv::dilate(occupied, occupied, cv::Mat());
    cv::Mat1i pieces;
    const int count = cv::connectedComponents(occupied, pieces, 8, CV_32S);
    std::vector<int> piece_size(static_cast<std::size_t>(count), 0);
    for (std::size_t i : points) ++piece_size[static_cast<std::size_t>(pieces(cell(i)))];
    std::vector<int> piece_label(static_cast<std::size_t>(count), -1);
    for (int p = 1; p < count; ++p)
      if (piece_size[static_cast<std::size_t>(p)] >= min_points) piece_label[static_cast<std::size_t>(p)] = next++;
    for (std::size_t i : points) labels[i] = piece_label[static_cast<std::size_t>(pieces(cell(i)))];
  }
  return labels;
}

}  // namespace aerial_lift
