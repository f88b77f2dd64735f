#include "aerial_lift/synth/renderer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "aerial_lift/core/error.h"
#include "aerial_lift/synth/appearance.h"
#include "aerial_lift/synth/city_mesh.h"
#include "aerial_lift/synth/hash_random.h"

namespace aerial_lift {

RayTable::RayTable(const Camera& camera, int samples_per_side)
    : width_(camera.width), height_(camera.height), samples_(samples_per_side * samples_per_side) {
  if (samples_per_side < 1 || samples_per_side > 8) throw Error("samples per pixel side must be 1 to 8");
  std::vector<Eigen::Vector2d> pixels;
  pixels.reserve(static_cast<std::size_t>(width_) * height_ * (samples_ + 1));
  for (int row = 0; row < height_; ++row)
    for (int col = 0; col < width_; ++col) {
      pixels.emplace_back(col + 0.5, row + 0.5);
      for (int sy = 0; sy < samples_per_side; ++sy)
        for (int sx = 0; sx < samples_per_side; ++sx) {
          const std::uint64_t h = hashKey({static_cast<std::uint64_t>(col), static_cast<std::uint64_t>(row),
                                           static_cast<std::uint64_t>(sy * samples_per_side + sx)});
          const double jx = unitInterval(h), jy = unitInterval(mixBits(h));
          pixels.emplace_back(col + (sx + jx) / samples_per_side, row + (sy + jy) / samples_per_side);
        }
    }
  const std::vector<Eigen::Vector2d> normalized = camera.pixelsToNormalized(pixels);
  rays_.reserve(normalized.size());
  for (const auto& n : normalized) rays_.push_back(n.cast<float>());
}

struct CityRenderer::Sample {
  RayHit hit;
  SurfacePoint point;
  std::uint8_t semantic_class = 0;
};

CityRenderer::CityRenderer(const City& city)
    : city_(city), tracer_(buildCityMesh(city)), sun_(city.sun.direction()) {}

CityRenderer::Sample CityRenderer::traceSample(const TraceCamera& camera, const Eigen::Vector2f& normalized) const {
  Sample sample;
  const Eigen::Vector3d direction =
      camera.rotation.transpose() * Eigen::Vector3d(normalized.x(), normalized.y(), 1.0);
  sample.hit = tracer_.intersect(camera.center, direction);
  if (!sample.hit.hit) return sample;
  const TriangleTag& tag = tracer_.tag(sample.hit.triangle);
  SurfacePoint& p = sample.point;
  p.position = camera.center + sample.hit.distance * direction;
  p.normal = sample.hit.normal.dot(direction) > 0 ? -sample.hit.normal : sample.hit.normal;
  p.building_id = tag.building_id;
  p.part = tag.part;
  p.surface = tag.surface;
  if (tag.surface == SurfaceKind::Ground) {
    p.ground = city_.groundAt(p.position.x(), p.position.y());
    p.surface = p.ground.surface;
  }
  sample.semantic_class = tag.semantic_class;
  return sample;
}

Eigen::Vector3f CityRenderer::shade(const Sample& sample) const {
  if (!sample.hit.hit) return skyRadiance();
  const SurfacePoint& p = sample.point;
  const Eigen::Vector3f albedo = surfaceAlbedo(city_, p);
  bool sunlit = p.normal.dot(sun_) > 0;
  if (sunlit) sunlit = !tracer_.occluded(p.position + 0.02 * p.normal, sun_, 0.0);
  return shadePoint(albedo, p.normal, sun_, sunlit);
}

void CityRenderer::traceRows(const TraceCamera& camera, const RayTable& rays, CityViewTruth& truth, cv::Mat3b* rgb) const {
  const int width = camera.intrinsics.width, height = camera.intrinsics.height;
  if (rays.width() != width || rays.height() != height) throw Error("internal: ray table of another camera size");
  truth.depth.create(height, width);
  truth.classes.create(height, width);
  truth.buildings.create(height, width);
  truth.surfaces.create(height, width);
  truth.parts.create(height, width);
  truth.normals.create(height, width);
  if (rgb) rgb->create(height, width);
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& range) {
    for (int row = range.begin(); row < range.end(); ++row)
      for (int col = 0; col < width; ++col) {
        const Sample centre = traceSample(camera, rays.centre(col, row));
        const bool hit = centre.hit.hit;
        truth.depth(row, col) = hit ? static_cast<float>(centre.hit.distance) : 0.0f;
        truth.classes(row, col) = hit ? centre.semantic_class : synth_class::kUnlabelled;
        truth.buildings(row, col) = hit ? centre.point.building_id : 0;
        truth.surfaces(row, col) = static_cast<std::uint8_t>(hit ? centre.point.surface : SurfaceKind::None);
        truth.parts(row, col) = hit ? static_cast<int>(centre.point.part) : 0;
        const Eigen::Vector3f n = centre.point.normal.cast<float>();
        truth.normals(row, col) = cv::Vec3f(n.x(), n.y(), n.z());
        if (!rgb) continue;
        Eigen::Vector3f sum = Eigen::Vector3f::Zero();
        for (int s = 0; s < rays.samplesPerPixel(); ++s) sum += shade(traceSample(camera, rays.sample(col, row, s)));
        sum /= static_cast<float>(rays.samplesPerPixel());
        (*rgb)(row, col) = cv::Vec3b(toSrgb8(sum.x()), toSrgb8(sum.y()), toSrgb8(sum.z()));
      }
  });
}

CityViewTruth CityRenderer::traceTruth(const TraceCamera& camera, const RayTable& rays) const {
  CityViewTruth truth;
  traceRows(camera, rays, truth, nullptr);
  return truth;
}

CityRendering CityRenderer::render(const TraceCamera& camera, const RayTable& rays) const {
  CityRendering view;
  traceRows(camera, rays, view.truth, &view.rgb);
  return view;
}

}  // namespace aerial_lift
