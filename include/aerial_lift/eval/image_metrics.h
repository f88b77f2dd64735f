#pragma once
// Fidelity of rendered test views against the reference photographs: PSNR and SSIM, as the paper
// reports them for novel-view synthesis.

#include <opencv2/core.hpp>

namespace aerial_lift {

// Both images must have the same size, channel count and depth, else Error. 8-bit images have a
// peak (data range) of 255; 32- or 64-bit float images are taken to lie in [0, 1] (peak 1).

// 10 log10(peak^2 / MSE), the MSE taken over every pixel and channel; +infinity for equal images.
double psnr(const cv::Mat& rendered, const cv::Mat& reference);

// Mean SSIM of Wang et al. 2004 with scikit-image's conventions, i.e. the value of
//   skimage.metrics.structural_similarity(rendered, reference, gaussian_weights=True, sigma=1.5,
//       use_sample_covariance=False, data_range=peak, channel_axis=-1)
// an 11 x 11 Gaussian window (sigma 1.5, truncated at 3.5 sigma), K1 = 0.01, K2 = 0.03, population
// (co)variances; the SSIM map is averaged over the pixels at least 5 pixels from every border
// (where the window lies inside the image), and the per-channel means are averaged. Computed in
// double precision. Needs images of at least 11 x 11 pixels. (Mega-NeRF's tf.image-style SSIM,
// which the Aerial Lifting code base prints, pads with zeros and averages over the whole image
// instead.)
double ssim(const cv::Mat& rendered, const cv::Mat& reference);

}  // namespace aerial_lift
