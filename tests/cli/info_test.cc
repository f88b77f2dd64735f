// aerial_lift info end to end: the report on a valid scene, and one clear line for each defect.

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "aerial_lift/core/image_io.h"
#include "aerial_lift/scene/colmap_model_io.h"
#include "aerial_lift/scene/depth_map.h"
#include "scene_builder.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;
using testing::runAerialLift;

void replaceInFile(const fs::path& path, const std::string& from, const std::string& to) {
  std::string text = testing::readFile(path);
  const auto pos = text.find(from);
  ASSERT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  std::ofstream(path, std::ios::binary) << text;
}

void convertModelToBinary(const fs::path& sparse) {
  const auto result = testing::runCommand("QT_QPA_PLATFORM=offscreen colmap model_converter --input_path " +
                                          testing::shellQuote(sparse.string()) + " --output_path " +
                                          testing::shellQuote(sparse.string()) + " --output_type BIN");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* name : {"cameras.txt", "images.txt", "points3D.txt"}) fs::remove(sparse / name);
}

TEST(InfoCommand, ReportsWhatTheSceneHolds) {
  testing::TempDir dir;
  testing::writeMiniScene(dir.path());
  const auto text = runAerialLift({"info", dir.path().string()});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("1 PINHOLE, 1 SIMPLE_RADIAL"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("EPSG:32649 (WGS 84 / UTM zone 49N)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("validation        ok"), std::string::npos) << text.out;

  const auto json = runAerialLift({"info", dir.path().string(), "--json"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto d = nlohmann::json::parse(json.out);
  EXPECT_EQ(d["cameras"], 2);
  EXPECT_EQ(d["registered_images"], 3);
  EXPECT_EQ(d["image_files"], 3);
  EXPECT_EQ(d["sparse_points"], 6);
  EXPECT_EQ(d["depth_maps"], 3);
  EXPECT_EQ(d["semantic_labels"], 3);
  EXPECT_EQ(d["sam_masks"]["json"], 1);
  EXPECT_EQ(d["dense_points"], 200);
  EXPECT_EQ(d["image_sizes"]["32x24"], 3);
  EXPECT_EQ(d["crs"]["epsg"], 32649);  // 113.9366 E lies in zone 49 (108-114 E)
  EXPECT_EQ(d["validation"]["status"], "ok");
}

TEST(InfoCommand, ReadsABinaryModelWrittenByColmap) {
  testing::TempDir dir;
  testing::writeMiniScene(dir.path());
  convertModelToBinary(dir / "sparse");
  const auto result = runAerialLift({"info", dir.path().string(), "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(nlohmann::json::parse(result.out)["sparse_points"], 6);
}

struct Defect {
  const char* name;
  const char* file;     // what the message must name
  const char* problem;  // what it must say
  std::function<void(const fs::path&)> inject;
};

void PrintTo(const Defect& defect, std::ostream* out) { *out << defect.name; }

class InfoDefect : public ::testing::TestWithParam<Defect> {};

TEST_P(InfoDefect, OneLineNamingTheFileAndNonZeroExit) {
  const Defect& defect = GetParam();
  testing::TempDir dir;
  testing::writeMiniScene(dir.path());
  defect.inject(dir.path());
  const auto result = runAerialLift({"--quiet", "info", dir.path().string()});
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_EQ(testing::countLines(result.err), 1) << result.err;
  EXPECT_EQ(result.err.rfind("aerial_lift: error: ", 0), 0u) << result.err;
  EXPECT_NE(result.err.find(defect.file), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(defect.problem), std::string::npos) << result.err;
  EXPECT_EQ(result.out, "");
}

const Defect kDefects[] = {
    {"MissingImage", "images/img_2.png", "not found", [](const fs::path& s) { fs::remove(s / "images/img_2.png"); }},
    {"UnreadableImage", "images/img_2.png", "not a readable image",
     [](const fs::path& s) { std::ofstream(s / "images/img_2.png") << "garbage"; }},
    {"ImageSize", "images/img_3.png", "image is 40x30 but camera 2",
     [](const fs::path& s) { writeRgbImage(s / "images/img_3.png", cv::Mat3b(30, 40, cv::Vec3b(1, 2, 3))); }},
    {"LabelSize", "labels/semantic/img_1.png", "semantic label map is 16x12",
     [](const fs::path& s) { writeImage(s / "labels/semantic/img_1.png", cv::Mat1b(12, 16, uchar(2))); }},
    {"DepthSize", "depth/img_1.png.geometric.bin", "depth map is 8x8",
     [](const fs::path& s) { writeColmapDepthMap(s / "depth/img_1.png.geometric.bin", cv::Mat1f(8, 8, 1.0f)); }},
    {"TruncatedDepth", "depth/img_2.png.geometric.bin", "truncated",
     [](const fs::path& s) { fs::resize_file(s / "depth/img_2.png.geometric.bin", 64); }},
    {"TruncatedBinaryModel", "sparse/images.bin", "truncated",
     [](const fs::path& s) {
       convertModelToBinary(s / "sparse");
       fs::resize_file(s / "sparse/images.bin", fs::file_size(s / "sparse/images.bin") - 7);
     }},
    {"CorruptBinaryModel", "sparse/points3D.bin", "corrupt",
     [](const fs::path& s) {
       convertModelToBinary(s / "sparse");
       std::fstream f(s / "sparse/points3D.bin", std::ios::in | std::ios::out | std::ios::binary);
       const std::uint64_t huge = ~0ull;
       f.write(reinterpret_cast<const char*>(&huge), 8);
     }},
    {"TrackToMissingImage", "sparse/points3D.txt", "references image 77",
     [](const fs::path& s) {
       SparseModel model = testing::miniSceneModel();
       model.points.begin()->second.track.back().image_id = 77;
       writeSparseModelText(model, s / "sparse");
     }},
    {"NonFinitePose", "sparse/images.txt", "non-finite pose",
     [](const fs::path& s) {
       SparseModel model = testing::miniSceneModel();
       model.images.at(3).rotation.w() = std::numeric_limits<double>::infinity();
       writeSparseModelText(model, s / "sparse");
     }},
    {"EmptyModel", "sparse/images.txt", "no registered images",
     [](const fs::path& s) {
       std::ofstream(s / "sparse/images.txt") << "# no images\n";
       std::ofstream(s / "sparse/points3D.txt") << "";
     }},
    {"UnsupportedCameraModel", "sparse/cameras.txt", "camera model OPENCV_FISHEYE is not supported",
     [](const fs::path& s) { replaceInFile(s / "sparse/cameras.txt", "PINHOLE 32 24 30 30", "OPENCV_FISHEYE 32 24 30 30"); }},
    {"MissingGeoreference", "geo.json", "not found", [](const fs::path& s) { fs::remove(s / "geo.json"); }},
    {"BadLatitude", "geo.json", "lat", [](const fs::path& s) { replaceInFile(s / "geo.json", "22.5431", "122.5431"); }},
    {"TruncatedDensePly", "dense.ply", "truncated",
     [](const fs::path& s) { fs::resize_file(s / "dense.ply", fs::file_size(s / "dense.ply") - 100); }},
    {"CorruptSamJson", "labels/sam/img_2.json", "invalid JSON",
     [](const fs::path& s) { std::ofstream(s / "labels/sam/img_2.json") << "[{\"segmentation\": "; }},
    {"SamRleOfWrongSize", "labels/sam/img_2.json", "RLE runs cover",
     [](const fs::path& s) {
       std::ofstream(s / "labels/sam/img_2.json") << R"([{"segmentation": {"size": [24, 32], "counts": [5, 5]}}])";
     }},
};

INSTANTIATE_TEST_SUITE_P(EachDefect, InfoDefect, ::testing::ValuesIn(kDefects),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(InfoCommand, MissingSceneFolder) {
  const auto result = runAerialLift({"info", "/nonexistent/scene"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err, "aerial_lift: error: /nonexistent/scene: directory not found\n");
}

TEST(Cli, UsageErrorsExitWithTwoAndHelpWithZero) {
  const auto unknown_command = runAerialLift({"frobnicate"});
  EXPECT_EQ(unknown_command.exit_code, 2);
  EXPECT_NE(unknown_command.err.find("frobnicate"), std::string::npos) << unknown_command.err;
  const auto unknown_option = runAerialLift({"info", "--bogus", "x"});
  EXPECT_EQ(unknown_option.exit_code, 2);
  EXPECT_NE(unknown_option.err.find("--bogus"), std::string::npos) << unknown_option.err;
  const auto nothing = runAerialLift({});
  EXPECT_EQ(nothing.exit_code, 2);
  const auto help = runAerialLift({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("info"), std::string::npos);
  const auto version = runAerialLift({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("aerial_lift 0."), std::string::npos);
}

}  // namespace
}  // namespace aerial_lift
