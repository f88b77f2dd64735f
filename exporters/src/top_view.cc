#include "top_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aerial_lift {

TopView::TopView(const Eigen::AlignedBox3d& bounds, std::uint64_t points, int max_pixels)
    : min_(bounds.min().head<2>()), low_(bounds.min().z()), high_(std::max(bounds.max().z(), bounds.min().z() + 1e-3)) {
  const Eigen::Vector2d size = (bounds.max() - bounds.min()).head<2>().cwiseMax(1e-3);
  const double spacing = std::sqrt(size.x() * size.y() / static_cast<double>(std::max<std::uint64_t>(points, 1)));
  cell_ = std::max(1.5 * spacing, size.maxCoeff() / max_pixels);
  columns_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell_)));
  top_.assign(static_cast<std::size_t>(columns_) * rows_, -std::numeric_limits<float>::infinity());
  color_.assign(top_.size(), Rgb8{0, 0, 0});
}

void TopView::add(const Eigen::Vector3d& position, const Rgb8* color) {
  const int column = std::clamp(static_cast<int>((position.x() - min_.x()) / cell_), 0, columns_ - 1);
  const int row = std::clamp(static_cast<int>((position.y() - min_.y()) / cell_), 0, rows_ - 1);
  const std::size_t at = static_cast<std::size_t>(row) * columns_ + column;
  if (position.z() <= top_[at]) return;
  top_[at] = static_cast<float>(position.z());
  if (color) {
    color_[at] = *color;
  } else {
    const auto grey = static_cast<std::uint8_t>(60.0 + 180.0 * std::clamp((position.z() - low_) / (high_ - low_), 0.0, 1.0));
    color_[at] = {grey, grey, grey};
  }
}

cv::Mat4b TopView::image() const {
  cv::Mat4b image(rows_, columns_, cv::Vec4b(0, 0, 0, 0));
  const auto filled = [&](int row, int column) { return std::isfinite(top_[static_cast<std::size_t>(row) * columns_ + column]); };
  for (int row = 0; row < rows_; ++row)
    for (int column = 0; column < columns_; ++column) {
      cv::Vec4b& pixel = image(rows_ - 1 - row, column);
      if (filled(row, column)) {
        const Rgb8& c = color_[static_cast<std::size_t>(row) * columns_ + column];
        pixel = cv::Vec4b(c[0], c[1], c[2], 255);
        continue;
      }
      // An empty cell with at least three filled neighbours takes their mean colour.
      int count = 0, sum[3] = {0, 0, 0};
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int r = row + dr, c = column + dc;
          if (r < 0 || c < 0 || r >= rows_ || c >= columns_ || !filled(r, c)) continue;
          const Rgb8& n = color_[static_cast<std::size_t>(r) * columns_ + c];
          for (int k = 0; k < 3; ++k) sum[k] += n[k];
          ++count;
        }
      if (count >= 3)
        pixel = cv::Vec4b(static_cast<std::uint8_t>(sum[0] / count), static_cast<std::uint8_t>(sum[1] / count),
                          static_cast<std::uint8_t>(sum[2] / count), 255);
    }
  return image;
}

}  // namespace aerial_lift
