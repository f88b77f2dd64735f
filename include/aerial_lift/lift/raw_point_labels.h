#pragma once
// The class the raw 2-D semantic labels (labels/semantic, as a segmenter gave them) give each dense
// point, before any lifting: what the viewer shows beside the lifted classes. Each view with labels
// that sees the point votes the label of its pixel; a view with MVS depth sees it only where its
// depth agrees (projectVisible's occlusion test), a view without depth wherever the point projects.
// The class most votes give wins (ties: the lower id); 0 (unlabelled) where no view sees the point.

#include <cstdint>
#include <vector>

namespace aerial_lift {

class PointSource;
class Scene;

// One class per point of `points`, in its order. Progress on stderr.
std::vector<std::uint8_t> rawPointLabels(const Scene& scene, PointSource& points);

}  // namespace aerial_lift
