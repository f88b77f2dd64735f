#include "aerial_lift/classify/ground_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "aerial_lift/core/error.h"
#include "toy_city.h"

namespace aerial_lift {
namespace {

TEST(GroundModel, FollowsSlopingGroundUnderRoofsAndCrowns) {
  const PointChunk city = testing::toyCity(1);
  const GroundModel ground(city.positions, {});
  EXPECT_GT(ground.groundCellShare(), 0.5);
  EXPECT_LT(ground.groundCellShare(), 0.95);
  std::vector<double> roof_errors, ground_errors;
  for (std::size_t i = 0; i < city.size(); ++i) {
    const Eigen::Vector3d& p = city.positions[i];
    const double error = std::abs(ground.groundZ(p.x(), p.y()) - (0.03 * p.x() + 0.01 * p.y()));  // the toy city's ground
    if (city.classes[i] == 2) ground_errors.push_back(error);
    if (city.classes[i] == 1) roof_errors.push_back(error);
  }
  const auto percentile = [](std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(p * (v.size() - 1))];
  };
  EXPECT_LT(percentile(ground_errors, 0.99), 0.15);  // the lowest point of a 1 m cell on a 3 % slope, 3 cm noise
  EXPECT_LT(percentile(roof_errors, 0.95), 0.3);     // under a roof, filled in from the ground 6-10 m away
  std::cerr << "ground model error: ground p50 " << percentile(ground_errors, 0.5) << " p99 " << percentile(ground_errors, 0.99)
            << " max " << percentile(ground_errors, 1.0) << "; under roofs p50 " << percentile(roof_errors, 0.5) << " p95 "
            << percentile(roof_errors, 0.95) << " max " << percentile(roof_errors, 1.0) << "\n";
  EXPECT_NEAR(ground.groundZ(-50.0, -50.0), ground.groundZ(0.0, 0.0), 0.2);  // beyond the grid: its edge
}

TEST(GroundModel, RefusesNoPoints) {
  EXPECT_THROW(GroundModel({}, {}), Error);
}

}  // namespace
}  // namespace aerial_lift
