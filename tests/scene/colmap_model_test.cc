#include <gtest/gtest.h>

#include <fstream>

#include "aerial_lift/core/error.h"
#include "aerial_lift/scene/colmap_model_io.h"
#include "scene_builder.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;
using testing::TempDir;

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void replaceInFile(const fs::path& path, const std::string& from, const std::string& to) {
  std::string text = testing::readFile(path);
  const auto pos = text.find(from);
  ASSERT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  std::ofstream(path, std::ios::binary) << text;
}

// Converts a text model with the real COLMAP (Debian's colmap package).
fs::path convertWithColmap(const fs::path& text_model, const fs::path& out, const char* type) {
  fs::create_directories(out);
  const auto result = testing::runCommand(
      "QT_QPA_PLATFORM=offscreen colmap model_converter --input_path " +
      testing::shellQuote(text_model.string()) + " --output_path " + testing::shellQuote(out.string()) +
      " --output_type " + type);
  EXPECT_EQ(result.exit_code, 0) << "colmap model_converter failed (is Debian's colmap installed?)\n"
                                 << result.out << result.err;
  return out;
}

TEST(ColmapModel, TextRoundTrip) {
  TempDir dir;
  const SparseModel model = testing::miniSceneModel();
  writeSparseModelText(model, dir.path());
  const SparseModel read = readSparseModelText(dir.path());
  std::string difference;
  EXPECT_TRUE(sameModel(model, read, 1e-12, &difference)) << difference;
  EXPECT_EQ(detectColmapFormat(dir.path()), ColmapFormat::Text);
}

TEST(ColmapModel, BinaryWrittenByColmapReadsBackIdenticallyToText) {
  TempDir dir;
  fs::create_directories(dir / "text");
  writeSparseModelText(testing::miniSceneModel(), dir / "text");
  const fs::path binary = convertWithColmap(dir / "text", dir / "bin", "BIN");
  ASSERT_EQ(detectColmapFormat(binary), ColmapFormat::Binary);
  const SparseModel from_text = readSparseModel(dir / "text");
  const SparseModel from_binary = readSparseModel(binary);
  std::string difference;
  EXPECT_TRUE(sameModel(from_text, from_binary, 1e-9, &difference)) << difference;
  EXPECT_EQ(from_binary.images.at(1).observations.back().point3D_id, kInvalidPoint3DId);
  EXPECT_EQ(from_binary.cameras.at(2).model, CameraModel::SimpleRadial);
}

TEST(ColmapModel, TruncatedAndCorruptBinaryFilesAreNamed) {
  TempDir dir;
  fs::create_directories(dir / "text");
  writeSparseModelText(testing::miniSceneModel(), dir / "text");
  const fs::path binary = convertWithColmap(dir / "text", dir / "bin", "BIN");
  const fs::path images = binary / "images.bin";
  const auto size = fs::file_size(images);
  fs::resize_file(images, size / 2);
  std::string message = errorOf([&] { readSparseModel(binary); });
  EXPECT_NE(message.find("images.bin: "), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;

  // A count claiming 2^60 cameras must be rejected before allocating.
  convertWithColmap(dir / "text", binary, "BIN");
  {
    std::fstream cameras(binary / "cameras.bin", std::ios::in | std::ios::out | std::ios::binary);
    const std::uint64_t huge = 1ull << 60;
    cameras.write(reinterpret_cast<const char*>(&huge), 8);
  }
  message = errorOf([&] { readSparseModel(binary); });
  EXPECT_NE(message.find("cameras.bin: corrupt or truncated"), std::string::npos) << message;
}

TEST(ColmapModel, ValidationErrorsNameTheFile) {
  TempDir dir;
  const fs::path model = dir.path();
  SparseModel broken = testing::miniSceneModel();
  broken.points.begin()->second.track[0].image_id = 99;
  writeSparseModelText(broken, model);
  auto message = errorOf([&] { readSparseModel(model); });
  EXPECT_NE(message.find("points3D.txt: the track of point 1 references image 99"), std::string::npos) << message;

  broken = testing::miniSceneModel();
  broken.images.at(2).translation.x() = std::numeric_limits<double>::quiet_NaN();
  writeSparseModelText(broken, model);
  message = errorOf([&] { readSparseModel(model); });
  EXPECT_NE(message.find("images.txt: image 2 (img_2.png) has a non-finite pose"), std::string::npos) << message;

  writeSparseModelText(testing::miniSceneModel(), model);
  replaceInFile(model / "cameras.txt", "PINHOLE", "FULL_OPENCV");
  message = errorOf([&] { readSparseModel(model); });
  EXPECT_NE(message.find("cameras.txt: line 4: camera model FULL_OPENCV is not supported"), std::string::npos)
      << message;

  SparseModel empty = testing::miniSceneModel();
  empty.images.clear();
  empty.points.clear();
  writeSparseModelText(empty, model);
  message = errorOf([&] { readSparseModel(model); });
  EXPECT_NE(message.find("images.txt: the model has no registered images"), std::string::npos) << message;

  fs::remove(model / "points3D.txt");
  message = errorOf([&] { readSparseModel(model); });
  EXPECT_NE(message.find("points3D.txt: not found"), std::string::npos) << message;
}

}  // namespace
}  // namespace aerial_lift
