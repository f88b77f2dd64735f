#include "aerial_lift/eval/image_metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

constexpr double kC1 = (0.01 * 255) * (0.01 * 255);

// Deterministic test patterns, written the same way in the scikit-image script quoted below.
cv::Mat patternA(int rows = 24, int cols = 32) {
  cv::Mat image(rows, cols, CV_8UC3);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      for (int k = 0; k < 3; ++k)
        image.at<cv::Vec3b>(r, c)[k] =
            static_cast<uchar>((r * 37 + c * 91 + k * 53 + ((r * c) % 17) * 7) % 256);
  return image;
}

cv::Mat patternB() {  // A plus bounded pseudo-noise in -20..20, clipped
  cv::Mat image = patternA();
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.cols; ++c)
      for (int k = 0; k < 3; ++k) {
        uchar& v = image.at<cv::Vec3b>(r, c)[k];
        v = static_cast<uchar>(std::clamp(v + (r * 13 + c * 29 + k * 7) % 41 - 20, 0, 255));
      }
  return image;
}

cv::Mat patternD() {  // unrelated to A
  cv::Mat image(24, 32, CV_8UC3);
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.cols; ++c)
      for (int k = 0; k < 3; ++k)
        image.at<cv::Vec3b>(r, c)[k] =
            static_cast<uchar>((r * 11 + c * c * 3 + k * 101 + (r * r * c) % 23) % 256);
  return image;
}

// 100 +- 50 checkerboard, plus an offset.
cv::Mat checkerboard(int size, int offset) {
  cv::Mat image(size, size, CV_8UC1);
  for (int r = 0; r < size; ++r)
    for (int c = 0; c < size; ++c)
      image.at<uchar>(r, c) = static_cast<uchar>(100 + ((r + c) % 2 == 0 ? 50 : -50) + offset);
  return image;
}

TEST(Psnr, KnownMeanSquaredError) {
  const cv::Mat reference(8, 8, CV_8UC3, cv::Scalar::all(100));
  cv::Mat rendered = reference.clone();
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c)
      rendered.at<cv::Vec3b>(r, c) = cv::Vec3b::all((r + c) % 2 ? 110 : 90);
  // Every sample is off by 10: MSE 100.
  EXPECT_NEAR(psnr(rendered, reference), 10.0 * std::log10(255.0 * 255.0 / 100.0), 1e-12);
  EXPECT_TRUE(std::isinf(psnr(reference, reference)));
}

TEST(Psnr, FloatImagesHavePeakOne) {
  const cv::Mat reference(4, 6, CV_32FC3, cv::Scalar::all(0.5));
  cv::Mat rendered = reference.clone();
  rendered.setTo(cv::Scalar::all(0.6f));
  rendered.rowRange(0, 2).setTo(cv::Scalar::all(0.4f));  // every sample off by 0.1: MSE 0.01
  EXPECT_NEAR(psnr(rendered, reference), 20.0, 1e-5);
  cv::Mat as_double_rendered, as_double_reference;
  rendered.convertTo(as_double_rendered, CV_64F);
  reference.convertTo(as_double_reference, CV_64F);
  EXPECT_NEAR(psnr(as_double_rendered, as_double_reference), 20.0, 1e-5);
}

TEST(Psnr, MatchesScikitImage) {
  // skimage.metrics.peak_signal_noise_ratio(B, A, data_range=255), scikit-image 0.19.3.
  EXPECT_NEAR(psnr(patternB(), patternA()), 26.867485203390196, 1e-9);
  EXPECT_NEAR(psnr(patternD(), patternA()), 7.833151962993123, 1e-9);
}

TEST(ImageMetrics, MismatchedOrUnsupportedImagesAreErrors) {
  const cv::Mat a(16, 16, CV_8UC3, cv::Scalar::all(1));
  EXPECT_THROW(psnr(a, cv::Mat(16, 17, CV_8UC3)), Error);
  EXPECT_THROW(ssim(a, cv::Mat(17, 16, CV_8UC3)), Error);
  EXPECT_THROW(psnr(a, cv::Mat(16, 16, CV_8UC1)), Error);
  EXPECT_THROW(ssim(a, cv::Mat(16, 16, CV_32FC3)), Error);
  const cv::Mat wide(16, 16, CV_16UC3, cv::Scalar::all(1));
  EXPECT_THROW(psnr(wide, wide), Error);
  EXPECT_THROW(psnr(cv::Mat(), cv::Mat()), Error);
  const cv::Mat small(10, 10, CV_8UC3, cv::Scalar::all(1));
  EXPECT_THROW(ssim(small, small), Error);
}

TEST(Ssim, OfAnImageWithItselfIsOne) {
  EXPECT_NEAR(ssim(patternA(), patternA()), 1.0, 1e-12);
  EXPECT_NEAR(ssim(checkerboard(11, 0), checkerboard(11, 0)), 1.0, 1e-12);  // one valid pixel
}

TEST(Ssim, ConstantImagesReduceToTheLuminanceTerm) {
  const cv::Mat x(12, 15, CV_8UC3, cv::Scalar::all(100));
  const cv::Mat y(12, 15, CV_8UC3, cv::Scalar::all(150));
  // Zero variances: SSIM = (2 mu_x mu_y + C1) / (mu_x^2 + mu_y^2 + C1).
  EXPECT_NEAR(ssim(x, y), (2 * 100.0 * 150.0 + kC1) / (100.0 * 100 + 150.0 * 150 + kC1), 1e-12);
}

TEST(Ssim, ConstantShiftOfACheckerboardInClosedForm) {
  // The Gaussian window (sigma 1.5, radius 5) maps the checkerboard s = (-1)^(r+c) to g^2 s with
  // g = sum_k w_k (-1)^k, so mu_x = 100 + 50 g^2 s and sigma_x^2 = 2500 (1 - g^4) everywhere.
  // Shifting by 20 leaves variances and covariance equal (contrast-structure term 1), and the SSIM
  // is the mean luminance term over the 10 x 10 valid pixels, half of them with s = +1.
  double weights[11], total = 0.0;
  for (int k = -5; k <= 5; ++k) total += weights[k + 5] = std::exp(-k * k / (2 * 1.5 * 1.5));
  double g = 0.0;
  for (int k = -5; k <= 5; ++k) g += (k % 2 == 0 ? 1.0 : -1.0) * weights[k + 5] / total;
  auto luminance = [&](double s) {
    const double mu_x = 100.0 + 50.0 * g * g * s, mu_y = mu_x + 20.0;
    return (2 * mu_x * mu_y + kC1) / (mu_x * mu_x + mu_y * mu_y + kC1);
  };
  const double expected = 0.5 * (luminance(1.0) + luminance(-1.0));
  EXPECT_NEAR(ssim(checkerboard(20, 20), checkerboard(20, 0)), expected, 1e-12);
  EXPECT_LT(expected, 1.0);
}

TEST(Ssim, MatchesScikitImage) {
  // Values of skimage.metrics.structural_similarity(A, B, gaussian_weights=True, sigma=1.5,
  // use_sample_covariance=False, data_range=..., channel_axis=-1), scikit-image 0.19.3, where the
  // arrays are built with the same formulas as patternA/B/D above (numpy meshgrid, indexing='ij').
  EXPECT_NEAR(ssim(patternB(), patternA()), 0.987443497836962, 1e-9);
  EXPECT_NEAR(ssim(patternD(), patternA()), -0.001933849539290, 1e-9);
  cv::Mat a_gray, b_gray;
  cv::extractChannel(patternA(), a_gray, 0);
  cv::extractChannel(patternB(), b_gray, 0);
  EXPECT_NEAR(ssim(b_gray, a_gray), 0.987574353124590, 1e-9);
  // Float images in [0, 1] (data_range=1) give the same value as their 8-bit originals.
  cv::Mat a_float, b_float;
  patternA().convertTo(a_float, CV_64F, 1.0 / 255);
  patternB().convertTo(b_float, CV_64F, 1.0 / 255);
  EXPECT_NEAR(ssim(b_float, a_float), 0.987443497836962, 1e-9);
  patternA().convertTo(a_float, CV_32F, 1.0 / 255);
  patternB().convertTo(b_float, CV_32F, 1.0 / 255);
  EXPECT_NEAR(ssim(b_float, a_float), 0.987443497836962, 1e-6);
}

TEST(Ssim, IsSymmetricAndWorksOnSubImages) {
  EXPECT_NEAR(ssim(patternA(), patternB()), ssim(patternB(), patternA()), 1e-14);
  // A region of interest (not continuous in memory) gives the same value as its copy.
  const cv::Mat big_a = patternA(60, 70), big_b = patternD();
  cv::Mat canvas_b(60, 70, CV_8UC3, cv::Scalar::all(7));
  big_b.copyTo(canvas_b(cv::Rect(20, 30, 32, 24)));
  const cv::Mat roi_a = big_a(cv::Rect(20, 30, 32, 24)), roi_b = canvas_b(cv::Rect(20, 30, 32, 24));
  ASSERT_FALSE(roi_a.isContinuous());
  EXPECT_NEAR(ssim(roi_a, roi_b), ssim(roi_a.clone(), roi_b.clone()), 1e-14);
}

TEST(Ssim, LargeImagesSpanSeveralTiles) {
  // 288 x 320 pixels are computed in several parallel tiles along both axes; the result must not
  // depend on that.
  cv::Mat big_a, big_b;
  cv::repeat(patternA(), 12, 10, big_a);
  cv::repeat(patternB(), 12, 10, big_b);
  // scikit-image 0.19.3 on np.tile(A, (12, 10, 1)) and np.tile(B, (12, 10, 1)).
  EXPECT_NEAR(ssim(big_b, big_a), 0.987442957487369, 1e-9);
}

}  // namespace
}  // namespace aerial_lift
