#pragma once
// How well the trained radiance field predicts the photos it did not see (the scene's test views),
// with no ground truth beyond the photos and the SfM model — so that quality is visible on a real
// survey too: PSNR with the mean appearance code over whole photos, and NeRF-W's protocol (the code
// fitted on the left half, PSNR on the right half, beside the mean code's on the same half), and
// with the code of the nearest training photo (taken just before or after, in the same light), all
// over an even subsample of the pixels (every 4th of every 4th row); and
// the rendered depth against the SfM points each held-out photo observes (median |rendered depth -
// SfM depth|, metres): independent of the field where it was trained without the sparse depth
// prior; with it, the same points (seen from training photos too) supervised the depth.

#include <nlohmann/json.hpp>
#include <optional>

#include "aerial_lift/field/scene_box.h"

namespace aerial_lift {

class Scene;
struct TrainedFields;

// {"views", "psnr_mean_code", "psnr_right_half_mean_code", "psnr_right_half_fitted_code",
// "psnr_nearest_code" (both null without appearance codes), "sfm_depth_points", "sfm_depth_error_median_m",
// "sfm_depth_error_p90_m"}; an empty object when the scene has no test views. With `region` (a
// block's box) only the pixels whose surface lies in it count (pixel_region.h), and only the
// photos with such pixels in both halves.
nlohmann::json evaluateHeldOutViews(const Scene& scene, const TrainedFields& fields,
                                    const std::optional<SceneBox>& region = std::nullopt);

}  // namespace aerial_lift
