// synth-segment, the synthetic segmenter of the segmenter protocol, on the tiny scene.

#include <gtest/gtest.h>

#include <fstream>

#include "aerial_lift/core/image_io.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/scene/scene.h"
#include "aerial_lift/scene/segmenter_protocol.h"
#include "aerial_lift/synth/city_mesh.h"
#include "aerial_lift/synth/label_noise.h"
#include "aerial_lift/synth/model_frame.h"
#include "aerial_lift/synth/renderer.h"
#include "test_support.h"
#include "tiny_scene.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

using testing::runAerialLift;
using testing::tinyCity;
using testing::tinyScene;

// The segmenter camera of a scene view (pinhole intrinsics of its camera, model-frame pose).
SegmenterCamera segmenterCamera(const Scene& scene, const View& view, const std::string& name) {
  const Image& image = scene.model().images.at(view.image_id);
  SegmenterCamera c;
  c.name = name;
  c.width = view.width();
  c.height = view.height();
  c.fx = view.camera->fx(), c.fy = view.camera->fy(), c.cx = view.camera->cx(), c.cy = view.camera->cy();
  c.rotation = image.rotationMatrix();
  c.translation = image.translation;
  return c;
}

// The same camera moved `metres` up in ENU.
SegmenterCamera raised(const Scene& scene, const View& view, const std::string& name, double metres) {
  SegmenterCamera c = segmenterCamera(scene, view, name);
  const CameraPose pose = enuPoseToModel(scene.georeference().modelToEnuTransform(), view.rotation,
                                         view.center + Eigen::Vector3d(0, 0, metres));
  c.rotation = pose.rotation;
  c.translation = pose.translation;
  return c;
}

testing::CommandResult segment(const fs::path& in, const fs::path& out) {
  return runAerialLift({"-q", "synth-segment", "--scene", tinyScene().string(), in.string(), out.string()});
}

TEST(SynthSegment, ReproducesTheLabelsOfACopiedView) {
  const Scene scene = Scene::open(tinyScene());
  testing::TempDir dir;
  fs::create_directories(dir / "in");
  std::vector<SegmenterCamera> cameras;
  for (const char* name : {"left_0001.png", "forward_0002.png"}) cameras.push_back(segmenterCamera(scene, *scene.findView(name), name));
  writeSegmenterCameras(dir / "in" / "cameras.json", cameras);
  const auto result = segment(dir / "in", dir / "out");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* stem : {"left_0001", "forward_0002"}) {
    const cv::Mat1b ours = readSingleChannelImage(dir / "out" / (std::string(stem) + ".png"), CV_8U);
    const cv::Mat1b scene_labels = scene.loadSemantic(*scene.findView(std::string(stem) + ".png"));
    ASSERT_EQ(ours.size(), scene_labels.size());
    EXPECT_EQ(cv::countNonZero(ours != scene_labels), 0) << stem;  // same camera, same noise draws
  }
}

// Share of the largest building's true roof pixels labelled ground, averaged over the cameras.
double meanRoofConfusion(const std::vector<SegmenterCamera>& cameras, const fs::path& labels, const Scene& scene,
                         double* roof_fraction) {
  const City& city = tinyCity();
  const CityRenderer renderer(city);
  double confusion = 0;
  *roof_fraction = 0;
  for (const SegmenterCamera& c : cameras) {
    TraceCamera camera;
    camera.intrinsics = Camera::pinhole(1, c.width, c.height, c.fx, c.fy, c.cx, c.cy);
    modelPoseToEnu(scene.georeference().modelToEnuTransform(), {c.rotation, c.translation}, camera.rotation, camera.center);
    const CityViewTruth truth = renderer.traceTruth(camera, RayTable(camera.intrinsics, 1));
    std::map<int, int> roofs;
    for (int y = 0; y < truth.buildings.rows; ++y)
      for (int x = 0; x < truth.buildings.cols; ++x)
        if (truth.buildings(y, x) && truth.surfaces(y, x) == static_cast<std::uint8_t>(SurfaceKind::Roof)) ++roofs[truth.buildings(y, x)];
    const auto largest = std::max_element(roofs.begin(), roofs.end(), [](auto& a, auto& b) { return a.second < b.second; });
    const cv::Mat1b noisy = readSingleChannelImage(labels / (fs::path(c.name).stem().string() + ".png"), CV_8U);
    int ground = 0;
    for (int y = 0; y < truth.buildings.rows; ++y)
      for (int x = 0; x < truth.buildings.cols; ++x)
        ground += truth.buildings(y, x) == largest->first && truth.surfaces(y, x) == static_cast<std::uint8_t>(SurfaceKind::Roof) &&
                  noisy(y, x) == synth_class::kGround;
    confusion += ground / double(largest->second) / cameras.size();
    *roof_fraction += largest->second / double(truth.buildings.total()) / cameras.size();
  }
  return confusion;
}

TEST(SynthSegment, GivesAViewsNoiseStatisticsAndLessConfusionFromHigherUp) {
  const Scene scene = Scene::open(tinyScene());
  const View& nadir = *scene.findView("nadir_0001.png");
  testing::TempDir dir;
  fs::create_directories(dir / "in");
  // 30 renamed copies of the nadir view (pinhole, distortion dropped) and 30 raised 200 m.
  std::vector<SegmenterCamera> copies, high;
  for (int k = 0; k < 30; ++k) {
    copies.push_back(segmenterCamera(scene, nadir, "copy_" + std::to_string(k) + ".png"));
    high.push_back(raised(scene, nadir, "high_" + std::to_string(k) + ".png", 200.0));
  }
  std::vector<SegmenterCamera> all = copies;
  all.insert(all.end(), high.begin(), high.end());
  writeSegmenterCameras(dir / "in" / "cameras.json", all);
  const auto result = segment(dir / "in", dir / "out");
  ASSERT_EQ(result.exit_code, 0) << result.err;

  // The view's own labels are a typical draw of the copies' noise: their class shares lie within
  // the copies' range.
  const cv::Mat1b view_labels = scene.loadSemantic(nadir);
  for (int c : {synth_class::kBuilding, synth_class::kGround, synth_class::kCar, synth_class::kTree}) {
    double lowest = 1, highest = 0;
    for (const SegmenterCamera& copy : copies) {
      const cv::Mat1b labels = readSingleChannelImage(dir / "out" / (fs::path(copy.name).stem().string() + ".png"), CV_8U);
      const double share = cv::countNonZero(labels == c) / double(labels.total());
      lowest = std::min(lowest, share), highest = std::max(highest, share);
    }
    const double share = cv::countNonZero(view_labels == c) / double(view_labels.total());
    EXPECT_GE(share, lowest - 0.005) << "class " << c;
    EXPECT_LE(share, highest + 0.005) << "class " << c;
    EXPECT_GT(highest - lowest, 0.001) << "class " << c;  // the copies' noise differs
  }
  // The large roof (a ≈ 0.2) is often labelled ground from the survey height; raised 200 m it
  // covers a ninth as much of the image, below a0, and keeps its class.
  double a_low = 0, a_high = 0;
  const double low = meanRoofConfusion(copies, dir / "out", scene, &a_low);
  const double from_high = meanRoofConfusion(high, dir / "out", scene, &a_high);
  EXPECT_GT(a_low, 0.1);
  EXPECT_LT(a_high, 0.04);
  LabelNoiseModel defaults;
  const double expected = defaults.confusionProbability(a_low, true) * 0.75;  // mean coverage 75 %
  EXPECT_NEAR(low, expected, 0.2);
  EXPECT_LT(from_high, 0.05);
}

TEST(SynthSegment, BadInputIsAOneLineErrorNamingTheFile) {
  testing::TempDir dir;
  fs::create_directories(dir / "in");
  auto expectError = [&](const std::string& needle) {
    const auto result = segment(dir / "in", dir / "out");
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_NE(result.err.find(needle), std::string::npos) << result.err;
    EXPECT_EQ(testing::countLines(result.err), 1) << result.err;
  };
  expectError("cameras.json: not found");
  std::ofstream(dir / "in" / "cameras.json") << R"({"images": [{"name": "a.png", "width": 10, "height": 10}]})";
  expectError("cameras.json: malformed camera entry");
  std::ofstream(dir / "in" / "cameras.json")
      << R"({"images": [{"name": "a.png", "width": 10, "height": 10, "fx": 5, "fy": 5, "cx": 5, "cy": 5,
                        "R": [[2, 0, 0], [0, 1, 0], [0, 0, 1]], "t": [0, 0, 0]}]})";
  expectError("is not a rotation");
  std::ofstream(dir / "in" / "cameras.json")
      << R"({"images": [{"name": "../a.png", "width": 10, "height": 10, "fx": 5, "fy": 5, "cx": 5, "cy": 5,
                        "R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "t": [0, 0, 0]}]})";
  expectError("relative file name inside the folder");
  std::ofstream(dir / "in" / "cameras.json")
      << R"({"images": [{"name": "views/a.png", "width": 10, "height": 10, "fx": 5, "fy": 5, "cx": 5, "cy": 5,
                        "R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "t": [0, 0, 0]}]})";
  fs::create_directories(dir / "not_synth");
  const auto no_city = runAerialLift({"-q", "synth-segment", "--scene", (dir / "not_synth").string(),
                                      (dir / "in").string(), (dir / "out").string()});
  EXPECT_EQ(no_city.exit_code, 1);
  EXPECT_NE(no_city.err.find("gt/city.json: not found"), std::string::npos) << no_city.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "views" / "a.png"));
  // The same input against a synthetic scene: labels under the image's own sub-folder and stem.
  ASSERT_EQ(segment(dir / "in", dir / "out").exit_code, 0);
  EXPECT_EQ(readSingleChannelImage(dir / "out" / "views" / "a.png", CV_8U).size(), cv::Size(10, 10));
}

}  // namespace
}  // namespace aerial_lift
