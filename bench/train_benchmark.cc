#include "aerial_lift/bench/train_benchmark.h"


#include <chrono>
#include <cmath>

#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/field_renderer.h"
#include "aerial_lift/field/geometry_trainer.h"
#include "aerial_lift/scene/scene.h"

#include "aerial_lift/bench/train_phases.h"
#include "peak_memory.h"

namespace aerial_lift {
namespace {

// Test-view pixels (every second row and column) with their true colours, view after view.
struct TestPixels {
  std::vector<Ray> rays;
  std::vector<Eigen::Vector3f> colours;
  std::vector<std::size_t> view_begin{0};  // the pixels of test view v: [view_begin[v], view_begin[v + 1])
};

TestPixels testPixels(const Scene& scene, const SceneBox& box) {
  TestPixels out;
  CameraRayCache cache;
  for (const View* view : scene.testViews()) {
    const cv::Mat3b image = scene.loadImage(*view);
    const CameraRays& rays = cache.get(*view->camera);
    for (int r = 0; r < view->height(); r += 2)
      for (int c = 0; c < view->width(); c += 2) {
        out.rays.push_back(pixelRay(*view, rays, r * view->width() + c, box));
        const cv::Vec3b& v = image(r, c);
        out.colours.emplace_back(v[0] / 255.0f, v[1] / 255.0f, v[2] / 255.0f);
      }
    out.view_begin.push_back(out.rays.size());
  }
  return out;
}

// The mean over the test views of each view's PSNR, as `eval` reports it.
double testPsnr(const TrainedFields& fields, const TestPixels& pixels) {
  RayOutputs out;
  FieldRenderer(fields).renderRays(pixels.rays, out);
  double psnr_sum = 0;
  const std::size_t views = pixels.view_begin.size() - 1;
  for (std::size_t v = 0; v < views; ++v) {
    double error = 0;
    for (std::size_t k = pixels.view_begin[v]; k < pixels.view_begin[v + 1]; ++k)
      error += (out.rgb[k].cwiseMax(0.0f).cwiseMin(1.0f) - pixels.colours[k]).squaredNorm() / 3.0;
    const double mse = error / std::max<std::size_t>(1, pixels.view_begin[v + 1] - pixels.view_begin[v]);
    psnr_sum += -10.0 * std::log10(std::max(1e-12, mse));
  }
  return psnr_sum / std::max<std::size_t>(1, views);
}

}  // namespace

nlohmann::json runTrainBenchmark(const TrainBenchmarkOptions& options) {
  const Scene scene = Scene::open(options.scene);
  const SceneBox box = SceneBox::fromScene(scene);
  RadianceFieldConfig defaults;
  if (options.appearance_codes)
    defaults.appearance_images = static_cast<int>(scene.trainViews().size());
  else
    defaults.appearance_dims = 0;  // the reference configuration of DESIGN.md §7
  const nlohmann::json overrides = options.config.value("geometry", nlohmann::json::object());
  nlohmann::json field_json = defaults.toJson(), training_json = GeometryTrainingConfig().toJson();
  field_json.merge_patch(overrides.value("field", nlohmann::json::object()));
  training_json.merge_patch(overrides.value("training", nlohmann::json::object()));
  const RadianceFieldConfig field_config = RadianceFieldConfig::fromJson(field_json);
  GeometryTrainingConfig config = GeometryTrainingConfig::fromJson(training_json);
  config.iterations = options.iterations;
  config.depth_prior = options.depth_prior;
  TrainingPixelsOptions pixel_options;
  pixel_options.depth = options.depth_prior;
  const TrainingPixels pixels(scene, scene.trainViews(), pixel_options);
  TrainedFields fields;
  fields.box = box;
  fields.marching = config.marching;
  fields.radiance = std::make_unique<RadianceField>(field_config, box, 1);
  fields.occupancy = std::make_unique<OccupancyGrid>(config.occupancy, box.extent(), config.marching.min_step);
  GeometryTrainer trainer(pixels, box, *fields.radiance, *fields.occupancy, config, 1);
  const TestPixels test = testPixels(scene, box);

  double train_seconds = 0, compute_seconds = 0, march_seconds = 0, forward_seconds = 0, backward_seconds = 0,
         optimiser_seconds = 0;
  std::uint64_t samples = 0, live_samples = 0, rays = 0;
  double time_to_target = -1;
  nlohmann::json curve = nlohmann::json::array();
  Progress progress("bench train", options.iterations, "it");
  while (trainer.iteration() < options.iterations && train_seconds < options.seconds) {
    const auto start = std::chrono::steady_clock::now();
    const StepStatistics s = trainer.step();
    train_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    compute_seconds += s.forward_seconds + s.backward_seconds + s.optimiser_seconds;
    march_seconds += s.march_seconds;
    forward_seconds += s.forward_seconds;
    backward_seconds += s.backward_seconds;
    optimiser_seconds += s.optimiser_seconds;
    samples += s.samples;
    live_samples += s.live_samples;
    rays += s.rays;
    progress.advance();
    if (trainer.iteration() % options.evaluate_every == 0 || trainer.iteration() == options.iterations) {
      const double psnr = testPsnr(fields, test);
      curve.push_back({{"iteration", trainer.iteration()}, {"train_seconds", train_seconds}, {"test_psnr", psnr}});
      progress.setNote("test psnr " + std::to_string(psnr));
      if (psnr >= options.target_psnr && time_to_target < 0) time_to_target = train_seconds;
    }
  }
  const int iterations = trainer.iteration();
  progress.finish();
  const nlohmann::json phases = timeGeometryPhases(pixels, box, *fields.radiance, *fields.occupancy, config, 5);
  return {{"scene", options.scene.string()},
          {"configuration", options.appearance_codes ? "default (appearance codes)" : "reference"},
          {"train_views", scene.trainViews().size()},
          {"test_pixels", test.rays.size()},
          {"iterations", iterations},
          {"train_seconds", train_seconds},
          {"seconds_per_iteration", train_seconds / std::max(1, iterations)},
          {"samples_per_second", samples / std::max(1e-9, compute_seconds)},
          {"live_samples_per_second", live_samples / std::max(1e-9, compute_seconds)},
          {"rays_per_second", rays / std::max(1e-9, train_seconds)},
          {"mean_samples_per_ray", double(samples) / std::max<std::uint64_t>(1, rays)},
          {"mean_live_samples_per_ray", double(live_samples) / std::max<std::uint64_t>(1, rays)},
          {"seconds_march", march_seconds},
          {"seconds_forward", forward_seconds},
          {"seconds_backward", backward_seconds},
          {"seconds_optimiser", optimiser_seconds},
          {"peak_rss_mb", peakRssMegabytes()},
          {"target_psnr", options.target_psnr},
          {"seconds_to_target_psnr", time_to_target},
          {"final_test_psnr", curve.empty() ? 0.0 : curve.back()["test_psnr"].get<double>()},
          {"phases", phases},
          {"curve", curve}};
}

}  // namespace aerial_lift
