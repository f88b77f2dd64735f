#include "aerial_lift/geo/similarity.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

Similarity3 scaledQuarterTurn() {
  Similarity3 s;
  s.scale = 2.0;
  s.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.translation = {1, 2, 3};
  return s;
}

std::string validationMessage(const Similarity3& s) {
  try {
    s.validate();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Similarity3, AppliesScaleRotationThenTranslation) {
  // Rz(90°) maps x to y: 2·(0, 1, 0) + (1, 2, 3).
  EXPECT_TRUE(scaledQuarterTurn().apply({1, 0, 0}).isApprox(Eigen::Vector3d(1, 4, 3), 1e-15));
  EXPECT_TRUE(Similarity3::identity().apply({4, 5, 6}).isApprox(Eigen::Vector3d(4, 5, 6)));
}

TEST(Similarity3, InverseUndoesApply) {
  const Similarity3 s = scaledQuarterTurn();
  const Similarity3 inverse = s.inverse();
  EXPECT_DOUBLE_EQ(inverse.scale, 0.5);
  const Eigen::Vector3d x(-7.5, 3.25, 120.0);
  EXPECT_LT((inverse.apply(s.apply(x)) - x).norm(), 1e-12);
  EXPECT_LT((s.apply(inverse.apply(x)) - x).norm(), 1e-12);
}

TEST(Similarity3, ComposeAppliesTheInnerTransformFirst) {
  const Similarity3 outer = scaledQuarterTurn();
  Similarity3 inner;
  inner.scale = 3.0;
  inner.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  inner.translation = {-4, 0.5, 9};
  const Eigen::Vector3d x(1.5, -2, 0.25);
  EXPECT_LT((outer.compose(inner).apply(x) - outer.apply(inner.apply(x))).norm(), 1e-12);
  const Similarity3 none = outer.compose(outer.inverse());
  EXPECT_NEAR(none.scale, 1.0, 1e-15);
  EXPECT_LT((none.apply(x) - x).norm(), 1e-12);
}

TEST(Similarity3, ValidatesFiniteness) {
  Similarity3 s = scaledQuarterTurn();
  s.translation.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(validationMessage(s).find("non-finite"), std::string::npos);
  s = scaledQuarterTurn();
  s.rotation(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_NE(validationMessage(s).find("non-finite"), std::string::npos);
}

TEST(Similarity3, ValidatesScale) {
  Similarity3 s = scaledQuarterTurn();
  s.scale = 0.0;
  EXPECT_NE(validationMessage(s).find("scale must be > 0"), std::string::npos);
  s.scale = -1.0;
  EXPECT_NE(validationMessage(s).find("scale must be > 0"), std::string::npos);
}

TEST(Similarity3, ValidatesRotation) {
  EXPECT_EQ(validationMessage(scaledQuarterTurn()), "");
  Similarity3 s;
  s.rotation(0, 1) = 1e-3;  // sheared
  EXPECT_NE(validationMessage(s).find("not orthonormal"), std::string::npos);
  s.rotation = Eigen::Matrix3d::Identity();
  s.rotation(2, 2) = -1.0;  // a mirror
  EXPECT_NE(validationMessage(s).find("determinant -1"), std::string::npos);
  // A rotation written with 8 significant digits is still accepted.
  s.rotation << 0.70710678, -0.70710678, 0, 0.70710678, 0.70710678, 0, 0, 0, 1;
  EXPECT_EQ(validationMessage(s), "");
}

}  // namespace
}  // namespace aerial_lift
