#include "announced_point_set.h"

#include "aerial_lift/core/error.h"
#include "aerial_lift/scene/class_table.h"

namespace aerial_lift {

AnnouncedPointSet::AnnouncedPointSet(const std::filesystem::path& path,
                                     const PointSetDescription& description)
    : path_(path),
      count_(description.count),
      colors_(description.has_colors),
      labels_(description.has_labels) {
  if (labels_ && !description.classes)
    throw fileError(path_, "a labelled point set needs its class table to name the classes");
  if (labels_)
    for (const ClassInfo& info : description.classes->classes())
      if (info.id >= 0 && info.id < 256) known_classes_[info.id] = true;
}

void AnnouncedPointSet::checkChunk(const PointChunk& chunk, std::uint64_t written) const {
  const std::size_t n = chunk.size();
  if (colors_ && chunk.colors.size() != n)
    throw fileError(path_, "a chunk lacks the announced colours");
  if (labels_ && (chunk.classes.size() != n || chunk.building_ids.size() != n ||
                  chunk.confidences.size() != n))
    throw fileError(path_,
                    "a chunk lacks the announced labels (classes, building ids, confidences)");
  if (n > count_ - written)
    throw fileError(path_, "more points written than the " + std::to_string(count_) +
                               " the point set description announced");
  if (labels_)
    for (std::size_t i = 0; i < n; ++i)
      if (!known_classes_[chunk.classes[i]])
        throw fileError(path_, "point " + std::to_string(written + i) + " has class id " +
                                   std::to_string(chunk.classes[i]) +
                                   ", which is not in the class table");
}

void AnnouncedPointSet::checkComplete(std::uint64_t written) const {
  if (written != count_)
    throw fileError(path_, std::to_string(written) + " points written, but the point set " +
                               "description announced " + std::to_string(count_));
}

}  // namespace aerial_lift
