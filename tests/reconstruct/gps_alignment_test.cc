#include "aerial_lift/reconstruct/gps_alignment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

// Camera centres of two flight lines in an arbitrary model frame, and their ENU positions under a
// known similarity, with GPS noise.
struct Survey {
  std::vector<Eigen::Vector3d> model, enu;
  Similarity3 truth;
};

Survey survey(double noise_m, std::uint64_t seed = 3) {
  Survey s;
  s.truth.scale = 37.5;
  s.truth.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -0.4, 1.0).normalized()).toRotationMatrix();
  s.truth.translation = {120.0, -40.0, 95.0};
  const Similarity3 inverse = s.truth.inverse();
  std::mt19937_64 random(seed);
  std::normal_distribution<double> gps(0.0, noise_m);
  for (int line = 0; line < 2; ++line)
    for (int k = 0; k < 12; ++k) {
      const Eigen::Vector3d enu(-110.0 + 20.0 * k, -60.0 + 120.0 * line, 120.0 + 2.0 * line);
      s.model.push_back(inverse.apply(enu));
      s.enu.push_back(enu + Eigen::Vector3d(gps(random), gps(random), 2 * gps(random)));
    }
  return s;
}

TEST(GpsAlignment, RecoversTheSimilarityFromNoisyGps) {
  const Survey s = survey(1.0);
  const GpsAlignment a = alignToGps(s.model, s.enu);
  EXPECT_NEAR(a.model_to_enu.scale, s.truth.scale, 0.01 * s.truth.scale);
  EXPECT_LT((a.model_to_enu.rotation - s.truth.rotation).norm(), 0.02);
  EXPECT_LT(a.median_residual_m, 3.0);
  EXPECT_GT(a.median_residual_m, 0.3);  // the GPS noise stays in the residuals, the fit does not absorb it
  for (bool inlier : a.inlier) EXPECT_TRUE(inlier);
}

TEST(GpsAlignment, APhotoWithABadFixDoesNotBendTheSurvey) {
  Survey s = survey(0.5);
  s.enu[5] += Eigen::Vector3d(80.0, -30.0, 40.0);
  s.enu[17] += Eigen::Vector3d(0.0, 0.0, -60.0);
  const GpsAlignment a = alignToGps(s.model, s.enu);
  EXPECT_FALSE(a.inlier[5]);
  EXPECT_FALSE(a.inlier[17]);
  EXPECT_GT(a.residual_m[5], 50.0);
  EXPECT_NEAR(a.model_to_enu.scale, s.truth.scale, 0.01 * s.truth.scale);
  EXPECT_LT(a.rms_horizontal_m, 1.5);
}

TEST(GpsAlignment, TooFewOrCollinearPositionsAreErrors) {
  const Survey s = survey(0.5);
  EXPECT_THROW(alignToGps({s.model[0], s.model[1]}, {s.enu[0], s.enu[1]}), Error);
  std::vector<Eigen::Vector3d> model(s.model.begin(), s.model.begin() + 12), enu(s.enu.begin(), s.enu.begin() + 12);
  for (Eigen::Vector3d& p : enu) p.y() = -60.0, p.z() = 120.0;  // one straight flight line
  try {
    alignToGps(model, enu);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("lie on one line"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aerial_lift
