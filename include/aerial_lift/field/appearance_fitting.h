#pragma once
// The appearance code of a photo the field was not trained on, fitted to some of its pixels with
// everything else frozen — NeRF-W's protocol for held-out views: fit the code on one half of the
// photo, score the other half. Adam on the code alone through the colour network.

#include <Eigen/Core>
#include <vector>

#include "aerial_lift/field/ray_marcher.h"
#include "aerial_lift/field/trained_fields.h"

namespace aerial_lift {

struct AppearanceFitOptions {
  int iterations = 100;
  float learning_rate = 2e-2f;
  // Samples lighter than this are left out of the fit, for speed: the fit then sees a little less
  // light than the renderer draws (its floor is 1e-4), a small bias against the fitted code.
  float min_weight = 1e-2f;
};

// `targets`: the photo's colours (0..1) at the rays. Starts from the mean code; the field needs codes.
Eigen::VectorXf fitAppearanceCode(const TrainedFields& fields, const std::vector<Ray>& rays,
                                  const std::vector<Eigen::Vector3f>& targets, const AppearanceFitOptions& options = {});

}  // namespace aerial_lift
