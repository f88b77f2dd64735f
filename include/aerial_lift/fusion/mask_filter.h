#pragma once
// Geometry-guided filtering of SAM masks (Aerial Lifting, Sec. 3.4): a mask nested in a larger one
// is a part of the same building — a rooftop structure, a roof facet — unless the larger mask spans
// very different heights. When the altitude spread (95th minus 5th percentile, through the rendered
// depth) of the larger mask with its nested ones stays below `min_height`, the nested mask is
// dropped and its pixels join the larger mask.

#include "aerial_lift/fusion/view_projection.h"
#include "aerial_lift/scene/sam_masks.h"

namespace aerial_lift {

struct MaskFilterResult {
  SamMaskSet masks;
  int dropped = 0;
};

MaskFilterResult filterNestedMasks(const SamMaskSet& masks, const DepthView& view, double min_height);

}  // namespace aerial_lift
