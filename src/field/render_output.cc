#include "aerial_lift/field/render_output.h"

#include "aerial_lift/core/image_io.h"
#include "aerial_lift/scene/depth_map.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {

cv::Mat3b colourizeClasses(const cv::Mat1b& classes, const ClassTable& table) {
  cv::Mat3b out(classes.size());
  for (int r = 0; r < classes.rows; ++r)
    for (int c = 0; c < classes.cols; ++c) {
      const int id = classes(r, c);
      const auto colour = table.contains(id) ? table.info(id).color : std::array<std::uint8_t, 3>{255, 255, 255};
      out(r, c) = cv::Vec3b(colour[0], colour[1], colour[2]);
    }
  return out;
}

void writeRenderedView(const std::filesystem::path& folder, const View& view, const RenderedView& rendered,
                       const ClassTable& classes, double metres_per_model_unit) {
  const std::filesystem::path base = folder / view.stem;
  std::filesystem::create_directories(base.parent_path());
  auto path = [&](const char* suffix) { return std::filesystem::path(base.string() + suffix); };
  writeRgbImage(path(".rgb.png"), rendered.rgb);
  writeColmapDepthMap(path(".depth.bin"), rendered.depth / static_cast<float>(metres_per_model_unit));
  if (!rendered.semantic.empty()) {
    writeImage(path(".semantic.png"), rendered.semantic);
    writeRgbImage(path(".semantic_color.png"), colourizeClasses(rendered.semantic, classes));
  }
  if (!rendered.instance.empty()) writeImage(path(".instance.png"), rendered.instance);
}

}  // namespace aerial_lift
