// EXIF of real drone photos read with Exiv2, checked against exiftool (an independent reader), and
// carried onto the copies that reconstruct writes.

#include "aerial_lift/reconstruct/photo_metadata.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "aerial_lift/core/error.h"
#include "external_tools.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

const fs::path kPhoto = testing::sharedDir() / "data/real/toledo/images/DJI_0064.JPG";

std::vector<double> exiftool(const fs::path& photo, const std::string& tags) {
  return testing::numbersIn(testing::runTool("exiftool", "libimage-exiftool-perl", "-n -T " + tags + " " + testing::shellQuote(photo.string())));
}

TEST(PhotoMetadata, GpsAndCameraAsExiftoolReadsThem) {
  const PhotoMetadata m = readPhotoMetadata(kPhoto);
  const std::vector<double> expected = exiftool(kPhoto, "-GPSLatitude -GPSLongitude -GPSAltitude -FocalLength -Orientation");
  ASSERT_EQ(expected.size(), 5u);
  ASSERT_TRUE(m.gps.has_value());
  EXPECT_NEAR(m.gps->lat, expected[0], 1e-9);
  EXPECT_NEAR(m.gps->lon, expected[1], 1e-9);  // west: negative
  EXPECT_LT(m.gps->lon, 0.0);
  EXPECT_NEAR(m.gps->height, expected[2], 1e-6);
  EXPECT_NEAR(m.focal_mm, expected[3], 1e-6);
  EXPECT_EQ(m.orientation, static_cast<int>(expected[4]));
  EXPECT_EQ(m.make, "DJI");
  EXPECT_EQ(m.model, "FC350");
}

TEST(PhotoMetadata, CopiedOntoADownscaledPhotoWithOrientationOne) {
  testing::TempDir dir;
  const fs::path copy = dir / "small.jpg";
  cv::Mat pixels = cv::imread(kPhoto.string());
  cv::resize(pixels, pixels, cv::Size(400, 300), 0, 0, cv::INTER_AREA);
  ASSERT_TRUE(cv::imwrite(copy.string(), pixels));
  EXPECT_FALSE(readPhotoMetadata(copy).gps.has_value());  // OpenCV writes no EXIF
  copyPhotoMetadata(kPhoto, copy, 400, 300);
  const std::vector<double> read = exiftool(copy, "-GPSLatitude -GPSLongitude -Orientation -ExifImageWidth -ExifImageHeight");
  const std::vector<double> original = exiftool(kPhoto, "-GPSLatitude -GPSLongitude");
  ASSERT_EQ(read.size(), 5u);
  EXPECT_NEAR(read[0], original[0], 1e-9);
  EXPECT_NEAR(read[1], original[1], 1e-9);
  EXPECT_EQ(read[2], 1);
  EXPECT_EQ(read[3], 400);
  EXPECT_EQ(read[4], 300);
  EXPECT_EQ(cv::imread(copy.string()).cols, 400);  // the pixels are untouched
}

TEST(PhotoMetadata, APhotoWithoutExifHasNoGpsAndAnUnreadableOneIsAnError) {
  testing::TempDir dir;
  cv::imwrite((dir / "plain.png").string(), cv::Mat3b(8, 8, cv::Vec3b(1, 2, 3)));
  const PhotoMetadata plain = readPhotoMetadata(dir / "plain.png");
  EXPECT_FALSE(plain.gps.has_value());
  EXPECT_EQ(plain.orientation, 1);
  std::ofstream(dir / "broken.jpg") << "not a jpeg";
  EXPECT_THROW(readPhotoMetadata(dir / "broken.jpg"), Error);
}

}  // namespace
}  // namespace aerial_lift
