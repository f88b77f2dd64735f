#include "aerial_lift/field/field_renderer.h"

#include <tbb/parallel_for.h>

#include "aerial_lift/field/weighted_samples.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace {
constexpr float kColourWeightFloor = 1e-4f;  // samples lighter than this do not change a pixel
constexpr std::size_t kRaysPerChunk = 1 << 14;
}  // namespace

FieldRenderer::FieldRenderer(const TrainedFields& fields) : fields_(fields) {}

void FieldRenderer::renderRays(const std::vector<Ray>& rays, RayOutputs& out, const Eigen::VectorXf& appearance,
                               RenderContent content) const {
  const std::size_t n = rays.size();
  const Eigen::MatrixXf code = appearance.size() > 0 ? Eigen::MatrixXf(appearance) : Eigen::MatrixXf(fields_.radiance->appearanceCode(-1));
  const bool everything = content == RenderContent::kEverything;
  const bool colour = everything, semantic = everything && fields_.semantic, instance = everything && fields_.instance;
  out.rgb.assign(colour ? n : 0, Eigen::Vector3f::Zero());
  out.t.assign(n, 0.0f);
  out.opacity.assign(n, 0.0f);
  out.label.assign(semantic ? n : 0, 0);
  out.confidence.assign(semantic ? n : 0, 0.0f);
  out.instance.assign(instance ? n : 0, 0);
  for (std::size_t chunk = 0; chunk < n; chunk += kRaysPerChunk) {
    const std::size_t count = std::min(kRaysPerChunk, n - chunk);
    const std::vector<Ray> batch(rays.begin() + chunk, rays.begin() + chunk + count);
    WeightedSamples samples;
    weightedSamples(*fields_.radiance, *fields_.occupancy, fields_.box, fields_.marching, batch,
                    kColourWeightFloor, samples);
    Eigen::MatrixXf input, rgb, semantic_input, logits, instance_input, instance_outputs;
    if (colour) fields_.radiance->evaluateColour(samples.geometry, samples.directions.data(), code, input, rgb, nullptr);
    if (semantic)
      fields_.semantic->forward(samples.positions.data(), samples.geometry, semantic_input, logits, nullptr);
    if (instance)
      fields_.instance->forward(samples.positions.data(), samples.geometry, instance_input, instance_outputs, nullptr);
    const Eigen::Vector3f background = fields_.radiance->backgroundColour();
    tbb::parallel_for(std::size_t(0), count, [&](std::size_t r) {
      const std::size_t o = chunk + r;
      const std::uint32_t begin = samples.ray_begin[r], end = samples.ray_begin[r + 1];
      Eigen::Vector3f rgb_sum = Eigen::Vector3f::Zero();
      float weight_sum = 0.0f, t = 0.0f;
      for (std::uint32_t s = begin; s < end; ++s) {
        if (colour) rgb_sum += samples.weights[s] * rgb.col(s);
        t += samples.weights[s] * samples.t[s];
        weight_sum += samples.weights[s];
      }
      out.opacity[o] = samples.opacity[r];
      if (colour) out.rgb[o] = rgb_sum + (1.0f - samples.opacity[r]) * background;
      out.t[o] = weight_sum > 0 ? t / weight_sum : 0.0f;
      if (semantic) {
        const Eigen::VectorXf rendered = compositeAlongRay(samples, logits, r);
        const Eigen::VectorXf e = (rendered.array() - rendered.maxCoeff()).exp();
        Eigen::Index best;
        (e / e.sum()).maxCoeff(&best);
        out.label[o] = end > begin ? static_cast<std::uint8_t>(best) : 0;
        out.confidence[o] = end > begin ? e[best] / e.sum() : 0.0f;
      }
      if (instance && (!semantic || out.label[o] == fields_.building_class) && end > begin) {
        const Eigen::VectorXf rendered = compositeAlongRay(samples, instance_outputs, r);
        out.instance[o] = fields_.instanceId(rendered.data(), surfacePoint(samples, r));
      }
    });
  }
}

RenderedView FieldRenderer::render(const View& view, RenderContent content) const {
  const CameraRays* camera_rays;
  {
    std::lock_guard<std::mutex> lock(cache_mutex_);
    camera_rays = &ray_cache_.get(*view.camera);
  }
  const int width = view.width(), height = view.height();
  std::vector<Ray> rays(std::size_t(width) * height);
  for (int p = 0; p < width * height; ++p) rays[p] = pixelRay(view, *camera_rays, p, fields_.box);
  RayOutputs out;
  renderRays(rays, out, fields_.radiance->appearanceCode(fields_.appearanceIndex(view.name)), content);
  const bool colour = content == RenderContent::kEverything, semantic = colour && fields_.semantic,
             instance = colour && fields_.instance;
  RenderedView image;
  if (colour) image.rgb.create(height, width);
  image.depth.create(height, width);
  image.opacity.create(height, width);
  if (semantic) image.semantic.create(height, width), image.confidence.create(height, width);
  if (instance) image.instance.create(height, width);
  for (int p = 0; p < width * height; ++p) {
    const int r = p / width, c = p % width;
    if (colour) {
      const Eigen::Vector3f rgb = out.rgb[p].cwiseMax(0.0f).cwiseMin(1.0f) * 255.0f + Eigen::Vector3f::Constant(0.5f);
      image.rgb(r, c) = cv::Vec3b(static_cast<uchar>(rgb.x()), static_cast<uchar>(rgb.y()), static_cast<uchar>(rgb.z()));
    }
    image.opacity(r, c) = out.opacity[p];
    image.depth(r, c) = out.opacity[p] >= 0.5f ? out.t[p] * camera_rays->direction(p).z() : 0.0f;
    if (semantic) {
      image.semantic(r, c) = out.label[p];
      image.confidence(r, c) = static_cast<uchar>(out.confidence[p] * 255.0f + 0.5f);
    }
    if (instance) image.instance(r, c) = static_cast<std::uint16_t>(std::min<std::uint32_t>(out.instance[p], 65535));
  }
  return image;
}

}  // namespace aerial_lift
