// The ray tracer and renderer against analytic cases: a 20 m box on flat ground.

#include <gtest/gtest.h>

#include <cmath>

#include "aerial_lift/synth/city_mesh.h"
#include "aerial_lift/synth/ray_tracer.h"
#include "aerial_lift/synth/renderer.h"

namespace aerial_lift {
namespace {

// Flat terrain with one 10 m × 10 m building, 20 m high, centred on the origin; sun in the east
// at 45° elevation.
City boxCity() {
  City city;
  city.seed = 3;
  CityBuilding b;
  b.id = 1;
  b.xs = {-5, 5};
  b.ys = {-5, 5};
  b.inside = {1};
  b.roof_z = {20};
  b.ground_z = 0;
  b.base_z = -1;
  city.buildings.push_back(b);
  city.sun.azimuth_deg = 90;
  city.sun.elevation_deg = 45;
  return city;
}

TEST(RayTracer, HitsTheRoofAndTheGroundAtTheirDistances) {
  const City city = boxCity();
  const RayTracer tracer(buildCityMesh(city));
  const RayHit roof = tracer.intersect({1, 2, 100}, {0, 0, -1});
  ASSERT_TRUE(roof.hit);
  EXPECT_NEAR(roof.distance, 80.0, 1e-4);
  EXPECT_EQ(tracer.tag(roof.triangle).building_id, 1);
  EXPECT_EQ(tracer.tag(roof.triangle).surface, SurfaceKind::Roof);
  EXPECT_NEAR(std::abs(roof.normal.z()), 1.0, 1e-9);

  const RayHit ground = tracer.intersect({30, -7, 100}, {0, 0, -2});  // distances in direction lengths
  ASSERT_TRUE(ground.hit);
  EXPECT_NEAR(ground.distance, 50.0, 1e-4);
  EXPECT_EQ(tracer.tag(ground.triangle).semantic_class, synth_class::kGround);

  // A slanted ray into the west wall: from (-20, 0, 10) towards +x, the wall at x = -5.
  const RayHit wall = tracer.intersect({-20, 0, 10}, {1, 0, 0});
  ASSERT_TRUE(wall.hit);
  EXPECT_NEAR(wall.distance, 15.0, 1e-4);
  EXPECT_EQ(tracer.tag(wall.triangle).surface, SurfaceKind::Wall);
  EXPECT_NEAR(std::abs(wall.normal.x()), 1.0, 1e-9);

  EXPECT_FALSE(tracer.intersect({0, 0, 100}, {0, 0, 1}).hit);            // up into the sky
  EXPECT_FALSE(tracer.intersect({1, 2, 100}, {0, 0, -1}, 0, 79.0).hit);  // t_far before the roof
}

TEST(RayTracer, FindsPointsInTheBuildingsShadow) {
  const City city = boxCity();
  const RayTracer tracer(buildCityMesh(city));
  const Eigen::Vector3d sun = city.sun.direction();
  EXPECT_NEAR(sun.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(sun.z(), std::sqrt(0.5), 1e-12);
  // The shadow of a 20 m box under a 45° sun from the east reaches 20 m west of its west wall.
  EXPECT_TRUE(tracer.occluded({-10, 0, 0.01}, sun));
  EXPECT_TRUE(tracer.occluded({-24, 0, 0.01}, sun));
  EXPECT_FALSE(tracer.occluded({-26, 0, 0.01}, sun));
  EXPECT_FALSE(tracer.occluded({10, 0, 0.01}, sun));  // east of the box, in the sun
  EXPECT_FALSE(tracer.occluded({-10, 8, 0.01}, sun));  // beside the shadow
}

TEST(Renderer, GivesTrueDepthClassesAndIdsForANadirCamera) {
  const City city = boxCity();
  const CityRenderer renderer(city);
  TraceCamera camera;
  camera.intrinsics = Camera::pinhole(1, 40, 30, 40, 40, 20, 15);
  camera.center = {0, 0, 100};
  camera.rotation << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // looking down, image up = north
  const RayTable rays(camera.intrinsics, 2);
  const CityRendering view = renderer.render(camera, rays);
  // The centre pixels look at the roof, 80 m away; the corners at the ground, 100 m deep.
  EXPECT_NEAR(view.truth.depth(15, 20), 80.0f, 1e-3);
  EXPECT_EQ(view.truth.classes(15, 20), synth_class::kBuilding);
  EXPECT_EQ(view.truth.buildings(15, 20), 1);
  EXPECT_NEAR(view.truth.depth(0, 0), 100.0f, 1e-3);
  EXPECT_EQ(view.truth.classes(0, 0), synth_class::kGround);
  EXPECT_EQ(view.truth.buildings(0, 0), 0);
  EXPECT_NEAR(view.truth.normals(15, 20)[2], 1.0f, 1e-6);  // facing the camera
  // The roof (10 m at 80 m with f = 40) spans 5 px, 6 where its edges fall on pixel centres; lit
  // ground is brighter than the ground in the box's shadow to the west.
  int building_pixels = 0;
  for (int r = 0; r < 30; ++r)
    for (int c = 0; c < 40; ++c) building_pixels += view.truth.buildings(r, c) == 1;
  EXPECT_GE(building_pixels, 25);
  EXPECT_LE(building_pixels, 36);
  const cv::Vec3b lit_ground = view.rgb(15, 35), shaded_ground = view.rgb(15, 12);
  EXPECT_EQ(view.truth.classes(15, 12), synth_class::kGround);
  EXPECT_GT(lit_ground[0] + lit_ground[1] + lit_ground[2], shaded_ground[0] + shaded_ground[1] + shaded_ground[2] + 60);
}

TEST(Renderer, TracesRaysThroughTheLensDistortion) {
  Camera camera;
  camera.model = CameraModel::SimpleRadial;
  camera.width = 64;
  camera.height = 48;
  camera.params = {50, 32, 24, -0.05};
  const RayTable rays(camera, 1);
  // Every stored ray projects back (distortion applied) onto its pixel centre.
  for (int row : {0, 10, 47})
    for (int col : {0, 31, 63}) {
      const Eigen::Vector2f n = rays.centre(col, row);
      const Eigen::Vector2d pixel = camera.normalizedToPixel(n.cast<double>());
      EXPECT_NEAR(pixel.x(), col + 0.5, 1e-3);
      EXPECT_NEAR(pixel.y(), row + 0.5, 1e-3);
    }
  // Barrel distortion (k < 0): the corner ray leans further out than a pinhole's would.
  EXPECT_LT(rays.centre(0, 0).x(), (0.5 - 32) / 50.0);
}

}  // namespace
}  // namespace aerial_lift
