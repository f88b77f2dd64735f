#pragma once
// Scale-adaptive semantic fusion (Aerial Lifting, Sec. 3.3): every view is seen again from a far
// camera — the same camera moved backward along its optical axis, so that roofs cover less of the
// image and the segmenter stops mistaking them for road — rendered by the radiance field and
// segmented. The far labels are carried back to the view through the rendered depth with an
// occlusion test (Eq. 4) and decide building versus ground; cars and trees are then put to a
// cross-view vote through the SAM masks (small_object_vote.h) and refined with SAM masks (a SAM
// mask whose IoU with a class mask exceeds 0.5 replaces it).

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "aerial_lift/fusion/small_object_vote.h"
#include "aerial_lift/fusion/view_projection.h"
#include "aerial_lift/scene/camera.h"
#include "aerial_lift/scene/class_table.h"
#include "aerial_lift/scene/sam_masks.h"

namespace aerial_lift {

class Scene;
class Run;
struct View;

struct FusionOptions {
  std::string segmenter;               // command with {in} and {out}
  double altitude_offset = 0.3;        // fraction of the field box's longest side, or metres
  bool altitude_offset_in_metres = false;
  std::string labels = "raw";          // the labels being fixed (raw)
  int batch_views = 64;                // far views segmented per segmenter call
  double sam_iou = 0.5;
  SmallObjectVoteOptions vote;
};

// The far camera of a view: its centre moved by `offset` metres backward along the optical axis;
// a pinhole with the view's focal lengths and principal point.
View farView(const View& view, double offset, const Camera& pinhole);
Camera pinholeOf(const Camera& camera, std::uint32_t id);

// Eq. 4 and the decision rule: `labels` of a view fused with `far_labels` seen through `view`'s
// depth into the far view (with its depth).
cv::Mat1b fuseWithFarLabels(const cv::Mat1b& labels, const DepthView& view, const cv::Mat1b& far_labels,
                            const DepthView& far_view, const ClassTable& classes);

// Car and tree masks replaced by SAM masks with IoU above `min_iou`.
void refineWithSamMasks(cv::Mat1b& labels, const SamMaskSet& masks, const ClassTable& classes, double min_iou);

// The `fuse` command: writes RUN/labels/fused/<stem>.png for every view (as one folder, atomically)
// and RUN/depth/<name>.bin, the rendered depth of every view (label grouping reuses it).
void fuseSemanticLabels(const Scene& scene, Run& run, const FusionOptions& options);

}  // namespace aerial_lift
