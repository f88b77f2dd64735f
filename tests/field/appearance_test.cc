// Per-photo appearance codes on the tiny synthetic city with one training photo made darker (an
// exposure change): its code takes the change instead of the geometry, and a code fitted on one
// half of a photo predicts the other half better than the mean code (NeRF-W's protocol).

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "aerial_lift/core/image_io.h"
#include "aerial_lift/field/appearance_fitting.h"
#include "aerial_lift/field/field_renderer.h"
#include "aerial_lift/field/geometry_trainer.h"
#include "aerial_lift/scene/scene.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

constexpr float kExposure = 0.55f;

// The tiny city with its first training photo at kExposure of its brightness.
const fs::path& darkenedScene() {
  static const fs::path scene = [] {
    const fs::path& path = testing::tinySyntheticScene(6);
    const Scene opened = Scene::open(path, {false});
    const View& first = *opened.trainViews().front();
    cv::Mat3b photo = opened.loadImage(first);
    photo.convertTo(photo, -1, kExposure);
    writeRgbImage(first.image_path, photo);
    return path;
  }();
  return scene;
}

struct Trained {
  TrainedFields fields;
  std::vector<const View*> views;
};

Trained train(const Scene& scene) {
  Trained t;
  t.views = scene.trainViews();
  t.fields.box = SceneBox::fromScene(scene);
  RadianceFieldConfig config;
  config.grid.log2_table_size = 16;
  config.appearance_images = static_cast<int>(t.views.size());
  GeometryTrainingConfig training;
  training.iterations = 300;
  training.samples_per_batch = 1 << 15;
  t.fields.marching = training.marching;
  t.fields.radiance = std::make_unique<RadianceField>(config, t.fields.box, 5);
  t.fields.occupancy = std::make_unique<OccupancyGrid>(training.occupancy, t.fields.box.extent(), training.marching.min_step);
  for (const View* view : t.views) t.fields.appearance_images.push_back(view->name);
  const TrainingPixels pixels(scene, t.views, {});
  GeometryTrainer trainer(pixels, t.fields.box, *t.fields.radiance, *t.fields.occupancy, training, 5);
  for (int i = 0; i < training.iterations; ++i) trainer.step();
  return t;
}

const Trained& trained() {
  static const Scene scene = Scene::open(darkenedScene(), {false});
  static const Trained t = train(scene);
  return t;
}

// Mean rendered brightness of a view's pixels (every 8th), with the given code.
double brightness(const TrainedFields& fields, const View& view, const Eigen::VectorXf& code) {
  CameraRayCache cache;
  std::vector<Ray> rays;
  for (int p = 0; p < view.width() * view.height(); p += 8) rays.push_back(pixelRay(view, cache.get(*view.camera), p, fields.box));
  RayOutputs out;
  FieldRenderer(fields).renderRays(rays, out, code);
  double sum = 0;
  for (const Eigen::Vector3f& rgb : out.rgb) sum += rgb.mean();
  return sum / rays.size();
}

TEST(AppearanceCodes, TheDarkenedPhotosCodeTakesItsExposure) {
  const Trained& t = trained();
  const RadianceField& field = *t.fields.radiance;
  const Eigen::VectorXf dark = field.appearanceCode(0), mean = field.appearanceCode(-1);
  double spread = 0;
  for (std::size_t k = 1; k < t.views.size(); ++k) spread += (field.appearanceCode(static_cast<int>(k)) - mean).norm();
  spread /= double(t.views.size() - 1);
  EXPECT_GT((dark - mean).norm(), 2.0 * spread);
  const double own = brightness(t.fields, *t.views.front(), dark), common = brightness(t.fields, *t.views.front(), mean);
  EXPECT_LT(own, 0.85 * common) << "rendered with its own code the photo is dark, with the mean code it is not";
}

TEST(AppearanceCodes, ACodeFittedOnTheLeftHalfPredictsTheRightHalf) {
  const Trained& t = trained();
  const Scene scene = Scene::open(darkenedScene(), {false});
  const View& view = *t.views.front();
  const cv::Mat3b photo = scene.loadImage(view);
  CameraRayCache cache;
  std::vector<Ray> left, right;
  std::vector<Eigen::Vector3f> left_colour, right_colour;
  for (int p = 0; p < view.width() * view.height(); p += 3) {
    const cv::Vec3b& c = photo(p / view.width(), p % view.width());
    const Eigen::Vector3f colour(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f);
    const Ray ray = pixelRay(view, cache.get(*view.camera), p, t.fields.box);
    if (p % view.width() < view.width() / 2) left.push_back(ray), left_colour.push_back(colour);
    else right.push_back(ray), right_colour.push_back(colour);
  }
  const Eigen::VectorXf fitted = fitAppearanceCode(t.fields, left, left_colour);
  const auto error = [&](const Eigen::VectorXf& code) {
    RayOutputs out;
    FieldRenderer(t.fields).renderRays(right, out, code);
    double sum = 0;
    for (std::size_t k = 0; k < right.size(); ++k) sum += (out.rgb[k] - right_colour[k]).squaredNorm();
    return sum / right.size();
  };
  EXPECT_LT(error(fitted), 0.6 * error(t.fields.radiance->appearanceCode(-1)));
}

}  // namespace
}  // namespace aerial_lift
