#pragma once
// Renders trained fields along rays and into whole views: RGB (in a photo's appearance), expected
// depth, opacity, the
// semantic argmax with its confidence (max softmax), and the building id from the instance field
// (for pixels the semantic field calls building). Views can be the scene's or any camera (the far
// views of label fusion).

#include <mutex>
#include <opencv2/core.hpp>
#include <vector>

#include "aerial_lift/field/trained_fields.h"
#include "aerial_lift/field/training_pixels.h"

namespace aerial_lift {

struct View;

// What a render computes: everything the loaded fields give, or the geometry alone (expected
// depth and opacity; no colour network, no label heads), for callers that need only depth.
enum class RenderContent { kEverything, kGeometryOnly };

// Per ray; rgb, label, confidence and instance are empty where the render did not compute them.
struct RayOutputs {
  std::vector<Eigen::Vector3f> rgb;
  std::vector<float> t;          // expected distance along the ray (normalised by opacity)
  std::vector<float> opacity;
  std::vector<std::uint8_t> label;
  std::vector<float> confidence;
  std::vector<std::uint32_t> instance;
};

struct RenderedView {
  cv::Mat3b rgb;         // empty for a geometry-only render
  cv::Mat1f depth;       // camera-frame z in metres; 0 where the ray hit nothing (opacity < 0.5)
  cv::Mat1f opacity;
  cv::Mat1b semantic;    // empty without a semantic field
  cv::Mat1b confidence;  // max softmax * 255
  cv::Mat1w instance;    // building ids; empty without an instance field
};

class FieldRenderer {
 public:
  explicit FieldRenderer(const TrainedFields& fields);

  // `appearance`: the appearance code the colours are rendered with; empty: the mean of the
  // training photos' codes.
  void renderRays(const std::vector<Ray>& rays, RayOutputs& out, const Eigen::VectorXf& appearance = {},
                  RenderContent content = RenderContent::kEverything) const;
  // A training photo with its own appearance code, any other view with the mean code.
  RenderedView render(const View& view, RenderContent content = RenderContent::kEverything) const;

 private:
  const TrainedFields& fields_;
  mutable std::mutex cache_mutex_;
  mutable CameraRayCache ray_cache_;
};

}  // namespace aerial_lift
