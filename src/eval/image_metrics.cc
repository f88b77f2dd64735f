#include "aerial_lift/eval/image_metrics.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

constexpr int kWindow = 11;           // 2 * int(3.5 * 1.5 + 0.5) + 1, as scikit-image derives it
constexpr int kRadius = kWindow / 2;  // also the border strip left out of the mean
constexpr double kSigma = 1.5;
constexpr double kK1 = 0.01;
constexpr double kK2 = 0.03;
// Output pixels per parallel tile: small enough that the ten double images of a tile stay in cache.
constexpr int kTileRows = 64;
constexpr int kTileCols = 256;

std::string describe(const cv::Mat& image) {
  return std::to_string(image.cols) + "x" + std::to_string(image.rows) + " " +
         cv::typeToString(image.type());
}

// Checks that the images can be compared and returns their peak value.
double peakValue(const cv::Mat& rendered, const cv::Mat& reference, const char* metric) {
  if (rendered.empty() || reference.empty()) throw Error(std::string(metric) + ": empty image");
  if (rendered.size() != reference.size() || rendered.type() != reference.type())
    throw Error(std::string(metric) + ": rendered image is " + describe(rendered) +
                " but the reference is " + describe(reference));
  switch (rendered.depth()) {
    case CV_8U:
      return 255.0;
    case CV_32F:
    case CV_64F:
      return 1.0;
    default:
      throw Error(std::string(metric) + ": unsupported pixel type " +
                  cv::typeToString(rendered.type()) + " (8-bit or float images only)");
  }
}

// Per-channel sums of the SSIM map over the output pixels `tile` of the valid region. Only the
// pixels the window needs are converted and filtered, so memory does not grow with image size.
void ssimTileSums(const cv::Mat& x_image, const cv::Mat& y_image, const cv::Rect& tile,
                  const cv::Mat& kernel, double c1, double c2, double* sums) {
  const int channels = x_image.channels();
  const cv::Rect source(tile.x - kRadius, tile.y - kRadius, tile.width + 2 * kRadius,
                        tile.height + 2 * kRadius);
  cv::Mat x, y;
  x_image(source).convertTo(x, CV_64F);
  y_image(source).convertTo(y, CV_64F);
  auto blur = [&](const cv::Mat& source) {
    cv::Mat result;
    // The border mode never reaches the pixels we read: they are kRadius from every tile edge.
    cv::sepFilter2D(source, result, CV_64F, kernel, kernel, cv::Point(-1, -1), 0,
                    cv::BORDER_REFLECT);
    return result;
  };
  const cv::Mat mu_x = blur(x), mu_y = blur(y);
  const cv::Mat xx = blur(x.mul(x)), yy = blur(y.mul(y)), xy = blur(x.mul(y));
  for (int r = kRadius; r < x.rows - kRadius; ++r) {
    const double* mx = mu_x.ptr<double>(r);
    const double* my = mu_y.ptr<double>(r);
    const double* ex2 = xx.ptr<double>(r);
    const double* ey2 = yy.ptr<double>(r);
    const double* exy = xy.ptr<double>(r);
    for (int c = kRadius; c < x.cols - kRadius; ++c) {
      for (int k = 0; k < channels; ++k) {
        const int i = c * channels + k;
        const double var_x = ex2[i] - mx[i] * mx[i];
        const double var_y = ey2[i] - my[i] * my[i];
        const double cov = exy[i] - mx[i] * my[i];
        const double numerator = (2.0 * mx[i] * my[i] + c1) * (2.0 * cov + c2);
        const double denominator = (mx[i] * mx[i] + my[i] * my[i] + c1) * (var_x + var_y + c2);
        sums[k] += numerator / denominator;
      }
    }
  }
}

}  // namespace

double psnr(const cv::Mat& rendered, const cv::Mat& reference) {
  const double peak = peakValue(rendered, reference, "psnr");
  const double squared_error = cv::norm(rendered, reference, cv::NORM_L2SQR);
  const double mse = squared_error / (static_cast<double>(rendered.total()) * rendered.channels());
  if (mse == 0.0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(peak * peak / mse);
}

double ssim(const cv::Mat& rendered, const cv::Mat& reference) {
  const double peak = peakValue(rendered, reference, "ssim");
  if (rendered.rows < kWindow || rendered.cols < kWindow)
    throw Error("ssim: images of " + std::to_string(rendered.cols) + "x" +
                std::to_string(rendered.rows) + " pixels are smaller than the 11x11 window");
  const double c1 = (kK1 * peak) * (kK1 * peak);
  const double c2 = (kK2 * peak) * (kK2 * peak);
  const cv::Mat kernel = cv::getGaussianKernel(kWindow, kSigma, CV_64F);
  const int channels = rendered.channels();
  const cv::Rect valid(kRadius, kRadius, rendered.cols - 2 * kRadius, rendered.rows - 2 * kRadius);
  const int tile_rows = (valid.height + kTileRows - 1) / kTileRows;
  const int tile_cols = (valid.width + kTileCols - 1) / kTileCols;
  const int tiles = tile_rows * tile_cols;
  // One slot per tile and channel, summed in order afterwards so the result is deterministic.
  std::vector<double> tile_sums(static_cast<std::size_t>(tiles) * channels, 0.0);
  tbb::parallel_for(0, tiles, [&](int t) {
    const int x0 = valid.x + (t % tile_cols) * kTileCols,
              y0 = valid.y + (t / tile_cols) * kTileRows;
    const cv::Rect tile(x0, y0, std::min(kTileCols, valid.x + valid.width - x0),
                        std::min(kTileRows, valid.y + valid.height - y0));
    ssimTileSums(rendered, reference, tile, kernel, c1, c2, &tile_sums[t * channels]);
  });
  const double valid_pixels = static_cast<double>(valid.area());
  double channel_mean_sum = 0.0;
  for (int k = 0; k < channels; ++k) {
    double sum = 0.0;
    for (int t = 0; t < tiles; ++t) sum += tile_sums[t * channels + k];
    channel_mean_sum += sum / valid_pixels;
  }
  return channel_mean_sum / channels;
}

}  // namespace aerial_lift
