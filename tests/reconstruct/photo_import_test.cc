#include "aerial_lift/reconstruct/photo_import.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "aerial_lift/core/error.h"
#include "external_tools.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

const fs::path kPhotos = testing::sharedDir() / "data/real/toledo/images";

TEST(PhotoImport, CopiesPhotosAsTheyAreAndGroupsThemByCameraBody) {
  testing::TempDir dir;
  fs::create_directories(dir / "photos");
  for (const char* name : {"1JI_0064.JPG", "DJI_0061.JPG", "DJI_0062.JPG"}) fs::copy_file(kPhotos / name, dir / "photos" / name);
  std::ofstream(dir / "photos" / "notes.txt") << "not a photo";
  const std::vector<SurveyPhoto> photos = importPhotos(dir / "photos", dir / "images");
  ASSERT_EQ(photos.size(), 3u);
  EXPECT_EQ(photos[0].name, "1JI_0064.JPG");
  EXPECT_EQ(photos[0].camera, "DJI FC300X 800x600 f3.61mm");
  EXPECT_EQ(photos[1].camera, "DJI FC350 800x600 f3.61mm");
  EXPECT_EQ(photos[1].camera, photos[2].camera);
  for (const SurveyPhoto& p : photos) {
    EXPECT_EQ(testing::readFile(dir / "images" / p.name), testing::readFile(kPhotos / p.name)) << "copied byte for byte";
    EXPECT_TRUE(p.metadata.gps.has_value());
  }
}

TEST(PhotoImport, DownscalesAndTurnsUprightKeepingTheExif) {
  testing::TempDir dir;
  fs::create_directories(dir / "photos");
  fs::copy_file(kPhotos / "DJI_0061.JPG", dir / "photos" / "turned.jpg");
  // Orientation 6: the stored pixels are to be turned 90 degrees clockwise to stand upright.
  testing::runTool("exiftool", "libimage-exiftool-perl", "-q -overwrite_original -n -Orientation=6 " +
                                                               testing::shellQuote((dir / "photos" / "turned.jpg").string()));
  const std::vector<SurveyPhoto> photos = importPhotos(dir / "photos", dir / "images", {400});
  ASSERT_EQ(photos.size(), 1u);
  EXPECT_EQ(photos[0].metadata.orientation, 6);
  EXPECT_EQ(photos[0].width, 300);  // upright: portrait
  EXPECT_EQ(photos[0].height, 400);
  const cv::Mat written = cv::imread((dir / "images" / "turned.jpg").string(), cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION);
  EXPECT_EQ(written.cols, 300);
  EXPECT_EQ(written.rows, 400);
  const std::vector<double> exif = testing::numbersIn(testing::runTool(
      "exiftool", "libimage-exiftool-perl", "-n -T -Orientation -GPSLatitude " + testing::shellQuote((dir / "images" / "turned.jpg").string())));
  ASSERT_EQ(exif.size(), 2u);
  EXPECT_EQ(exif[0], 1);
  EXPECT_NEAR(exif[1], photos[0].metadata.gps->lat, 1e-9);
}

TEST(PhotoImport, AFolderWithoutPhotosIsAnError) {
  testing::TempDir dir;
  fs::create_directories(dir / "empty");
  try {
    importPhotos(dir / "empty", dir / "images");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("holds no photos"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aerial_lift
