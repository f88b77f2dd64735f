#pragma once
// Files of a rendered view, as `render` writes them into its output folder:
//   <stem>.rgb.png            RGB
//   <stem>.depth.bin          camera-frame depth in the scene's model units (COLMAP depth format)
//   <stem>.semantic.png       8-bit class ids, and <stem>.semantic_color.png in the class colours
//   <stem>.instance.png       16-bit building ids (0 = none)

#include <filesystem>

#include "aerial_lift/field/field_renderer.h"
#include "aerial_lift/scene/class_table.h"

namespace aerial_lift {

void writeRenderedView(const std::filesystem::path& folder, const View& view, const RenderedView& rendered,
                       const ClassTable& classes, double metres_per_model_unit);

// Class ids painted in the table's colours (RGB).
cv::Mat3b colourizeClasses(const cv::Mat1b& classes, const ClassTable& table);

}  // namespace aerial_lift
