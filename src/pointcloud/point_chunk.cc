#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

void PointChunk::clear() {
  positions.clear();
  normals.clear();
  colors.clear();
  classes.clear();
  building_ids.clear();
  confidences.clear();
}

void PointChunk::resize(std::size_t count, bool with_normals, bool with_colors, bool with_labels) {
  positions.resize(count);
  normals.resize(with_normals ? count : 0);
  colors.resize(with_colors ? count : 0);
  classes.resize(with_labels ? count : 0);
  building_ids.resize(with_labels ? count : 0);
  confidences.resize(with_labels ? count : 0);
}

}  // namespace aerial_lift
