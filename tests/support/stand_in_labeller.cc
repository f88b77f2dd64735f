// A stand-in for a user's segmenter and SAM in the tests of real photos (no model weights here):
// `stand_in_labeller semantic IN OUT` writes OUT/<stem>.png class maps by colour rules (green:
// tree, dark or reddish: building, the rest: ground), `stand_in_labeller sam IN OUT` writes 16-bit
// instance ids, one per connected "building" region. It speaks the segmenter command protocol
// (IN/cameras.json and the images), so every path of aerial_lift's side runs for real.

#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

#include "aerial_lift/core/image_io.h"
#include "aerial_lift/scene/segmenter_protocol.h"

namespace {

constexpr std::uint8_t kBuilding = 1, kGround = 2, kTree = 4;

cv::Mat1b classes(const cv::Mat3b& rgb) {
  cv::Mat1b map(rgb.size(), kGround);
  for (int r = 0; r < rgb.rows; ++r)
    for (int c = 0; c < rgb.cols; ++c) {
      const int red = rgb(r, c)[0], green = rgb(r, c)[1], blue = rgb(r, c)[2];
      if (green > red + 12 && green > blue + 6) map(r, c) = kTree;
      else if (std::max({red, green, blue}) < 95 || (red > green + 25 && red > blue + 25)) map(r, c) = kBuilding;
    }
  cv::medianBlur(map, map, 5);
  return map;
}

cv::Mat1w instances(const cv::Mat3b& rgb) {
  cv::Mat1b building = classes(rgb) == kBuilding;
  cv::morphologyEx(building, building, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  cv::Mat1i labels, stats;
  cv::Mat centroids;
  const int count = cv::connectedComponentsWithStats(building, labels, stats, centroids, 8, CV_32S);
  cv::Mat1w ids(rgb.size(), 0);
  std::uint16_t next = 0;
  std::vector<std::uint16_t> id_of(count, 0);
  for (int k = 1; k < count; ++k)
    if (stats(k, cv::CC_STAT_AREA) >= 50) id_of[k] = ++next;
  for (int r = 0; r < rgb.rows; ++r)
    for (int c = 0; c < rgb.cols; ++c) ids(r, c) = id_of[labels(r, c)];
  return ids;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 4 || (std::string(argv[1]) != "semantic" && std::string(argv[1]) != "sam")) {
    std::fprintf(stderr, "usage: stand_in_labeller semantic|sam IN OUT\n");
    return 2;
  }
  const bool sam = std::string(argv[1]) == "sam";
  const fs::path in = argv[2], out = argv[3];
  for (const aerial_lift::SegmenterCamera& camera : aerial_lift::readSegmenterCameras(in / "cameras.json")) {
    const cv::Mat3b rgb = aerial_lift::readRgbImage(in / camera.name);
    const fs::path file = out / fs::path(camera.name).replace_extension(".png");
    if (sam) aerial_lift::writeImage(file, instances(rgb));
    else aerial_lift::writeImage(file, classes(rgb));
  }
  return 0;
}
