#pragma once
// The radiance field's depth of every scene view, rendered once by `fuse` (or on demand) and kept
// in RUN/depth/<image name>.bin (COLMAP depth format, metres), for the stages that move labels
// between views through depth.

#include <filesystem>
#include <opencv2/core.hpp>

namespace aerial_lift {

class Run;
class FieldRenderer;
struct View;

std::filesystem::path renderedDepthFolder(const Run& run);
void writeRenderedDepth(const Run& run, const View& view, const cv::Mat1f& depth_metres);
// The stored depth, or a fresh render (then stored) when there is none.
cv::Mat1f renderedDepth(const Run& run, const View& view, const FieldRenderer& renderer);

}  // namespace aerial_lift
