#include "aerial_lift/pointcloud/box_filter.h"

namespace aerial_lift {
namespace {

template <typename T>
void keepRows(std::vector<T>& values, const std::vector<std::size_t>& rows) {
  if (values.empty()) return;
  for (std::size_t k = 0; k < rows.size(); ++k) values[k] = values[rows[k]];
  values.resize(rows.size());
}

}  // namespace

bool BoxFilter::read(std::size_t max_points, PointChunk& chunk) {
  // Source chunks until one has a point in the box (a chunk of the source holds at most
  // max_points, so the output does too).
  while (source_.read(max_points, input_)) {
    std::vector<std::size_t> rows;
    for (std::size_t k = 0; k < input_.size(); ++k)
      if (box_.contains(input_.positions[k])) rows.push_back(k), indices_.push_back(next_index_ + k);
    next_index_ += input_.size();
    if (rows.empty()) continue;
    keepRows(input_.positions, rows);
    keepRows(input_.normals, rows);
    keepRows(input_.colors, rows);
    keepRows(input_.classes, rows);
    keepRows(input_.building_ids, rows);
    keepRows(input_.confidences, rows);
    std::swap(chunk, input_);
    return true;
  }
  chunk.clear();
  return false;
}

}  // namespace aerial_lift
