#pragma once
// Which 2-D labels a stage trains on. Semantic: "raw" (the scene's labels/semantic), "fused"
// (RUN/labels/fused, from label fusion) or "gt" (a synthetic scene's gt/semantic). Instance:
// "sam" (the scene's SAM masks), the name of a RUN/labels folder written by instance grouping
// (e.g. "groups"; ids local to each view, like SAM's) or "gt" (gt/instance, ids consistent across
// views); except for gt, supervision is restricted to the pixels the semantic labels call building.
// In the run of a block of several (Run::clipsPixelsToBox), the semantic labels are 0 (unlabelled)
// outside the block's share of each photo (pixel_region.h), and so the instance labels are too.

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "aerial_lift/field/instance_trainer.h"

namespace aerial_lift {

class Scene;
class Run;
struct View;

using SemanticSource = std::function<cv::Mat1b(const View&)>;

SemanticSource semanticSource(const Scene& scene, const Run& run, const std::string& kind);
InstanceLabels instanceLabels(const Scene& scene, const Run& run, const std::string& kind,
                              const SemanticSource& semantic, const std::vector<const View*>& views);

}  // namespace aerial_lift
