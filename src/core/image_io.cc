#include "aerial_lift/core/image_io.h"

#include <cpl_error.h>
#include <gdal_priv.h>

#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"

namespace aerial_lift {

cv::Size probeImageSize(const std::filesystem::path& path) {
  requireReadableFile(path);
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  CPLPushErrorHandler(CPLQuietErrorHandler);
  GDALDataset* dataset = static_cast<GDALDataset*>(
      GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
  CPLPopErrorHandler();
  if (!dataset) throw fileError(path, "not a readable image");
  const cv::Size size(dataset->GetRasterXSize(), dataset->GetRasterYSize());
  GDALClose(dataset);
  return size;
}

cv::Mat3b readRgbImage(const std::filesystem::path& path) {
  requireReadableFile(path);
  const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw fileError(path, "cannot be decoded as an image");
  cv::Mat3b rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

cv::Mat readSingleChannelImage(const std::filesystem::path& path, int depth) {
  requireReadableFile(path);
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw fileError(path, "cannot be decoded as an image");
  if (image.channels() != 1)
    throw fileError(path, "must be a single-channel image of ids, found " +
                              std::to_string(image.channels()) + " channels");
  if (image.depth() == depth) return image;
  if (image.depth() == CV_8U && depth == CV_16U) {
    cv::Mat widened;
    image.convertTo(widened, CV_16U);
    return widened;
  }
  throw fileError(path, depth == CV_8U ? "must be an 8-bit image of class ids"
                                       : "must be a 16-bit image of instance ids");
}

void writeImage(const std::filesystem::path& path, const cv::Mat& image) {
  writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
    if (!cv::imwrite(temporary.string(), image)) throw fileError(path, "cannot be written");
  });
}

void writeRgbImage(const std::filesystem::path& path, const cv::Mat3b& rgb) {
  cv::Mat3b bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  writeImage(path, bgr);
}

void writeRgbaImage(const std::filesystem::path& path, const cv::Mat4b& rgba) {
  cv::Mat4b bgra;
  cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
  writeImage(path, bgra);
}

}  // namespace aerial_lift
