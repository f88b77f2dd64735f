#pragma once
// A block's share of a photo (blocks/block_plan.h): the pixels whose surface lies in the block's box.
// A photo that crosses a block also sees the ground of its neighbours; a block's fields learn only
// what lies in their box, so the other pixels are left to the blocks that hold them. The surface is
// the pixel's MVS depth, or for a view without it the guide depth of its SfM points; a pixel with
// neither is kept where its ray crosses the box.

#include <opencv2/core.hpp>

#include "aerial_lift/field/scene_box.h"

namespace aerial_lift {

class Scene;
struct View;
class CameraRays;

// 1 where the pixel's surface (camera-frame depth `depth_z`, 0 or an empty map = unknown) lies in
// `region`; the view's size.
cv::Mat1b pixelsInRegion(const View& view, const CameraRays& rays, const cv::Mat1f& depth_z, const SceneBox& region);

// The same with the view's own depth: its MVS depth map, else the guide of its SfM points.
cv::Mat1b pixelsInRegion(const Scene& scene, const View& view, const SceneBox& region);

}  // namespace aerial_lift
