#include "aerial_lift/synth/survey.h"

#include <cmath>
#include <array>
#include <cstdio>

#include <Eigen/Geometry>

#include "aerial_lift/synth/hash_random.h"

namespace aerial_lift {

const char* rigCameraName(int rig_camera) {
  static const char* const kNames[kRigCameras] = {"nadir", "forward", "backward", "left", "right"};
  return rig_camera >= 0 && rig_camera < kRigCameras ? kNames[rig_camera] : "camera";
}

Eigen::Matrix3d lookRotation(const Eigen::Vector3d& view, const Eigen::Vector3d& image_right) {
  const Eigen::Vector3d z = view.normalized();
  const Eigen::Vector3d x = (image_right - image_right.dot(z) * z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d rotation;
  rotation.row(0) = x.transpose();
  rotation.row(1) = y.transpose();
  rotation.row(2) = z.transpose();
  return rotation;
}

TraceCamera Survey::traceCamera(const SurveyImage& image) const {
  TraceCamera camera;
  camera.intrinsics = cameras[static_cast<std::size_t>(image.rig_camera)];
  camera.rotation = image.rotation;
  camera.center = image.center;
  return camera;
}

Survey planSurvey(const SynthPreset& preset, std::uint64_t seed) {
  Survey survey;
  KeyedRandom rng(hashKey(seed, RandomStream::City, {500}));
  const double f = preset.nadirFocal();
  Camera nadir;
  nadir.id = 1;
  nadir.model = CameraModel::SimpleRadial;
  nadir.width = preset.width;
  nadir.height = preset.height;
  nadir.params = {f * rng.uniform(0.998, 1.002), preset.width / 2.0 + rng.uniform(-1, 1),
                  preset.height / 2.0 + rng.uniform(-1, 1), preset.nadir_radial_k};
  survey.cameras.push_back(nadir);
  for (int k = 1; k < kRigCameras; ++k) {
    const double fx = f * preset.oblique_focal_factor * rng.uniform(0.997, 1.003);
    survey.cameras.push_back(Camera::pinhole(static_cast<std::uint32_t>(k + 1), preset.width, preset.height, fx,
                                             fx * rng.uniform(0.9995, 1.0005), preset.width / 2.0 + rng.uniform(-1.5, 1.5),
                                             preset.height / 2.0 + rng.uniform(-1.5, 1.5)));
  }

  const double tilt = preset.oblique_tilt_deg * M_PI / 180.0;
  int station = 0;
  for (int line = 0; line < preset.flight_lines; ++line)
    for (int k = 0; k < preset.stations_per_line; ++k) {
      const bool north = line % 2 == 0;
      const int along = north ? k : preset.stations_per_line - 1 - k;
      KeyedRandom jitter(hashKey(seed, RandomStream::City, {501, static_cast<std::uint64_t>(station)}));
      const Eigen::Vector3d centre((line - 0.5 * (preset.flight_lines - 1)) * preset.lineSpacing() + jitter.uniform(-0.5, 0.5),
                                   (along - 0.5 * (preset.stations_per_line - 1)) * preset.stationSpacing() +
                                       jitter.uniform(-0.5, 0.5),
                                   preset.altitude + jitter.uniform(-0.4, 0.4));
      const double yaw = (north ? 0.0 : M_PI) + jitter.uniform(-1, 1) * M_PI / 180;
      // Body axes: forward, right, up (with a little roll and pitch).
      const Eigen::Matrix3d attitude =
          (Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(jitter.uniform(-0.5, 0.5) * M_PI / 180, Eigen::Vector3d::UnitX()) *
           Eigen::AngleAxisd(jitter.uniform(-0.5, 0.5) * M_PI / 180, Eigen::Vector3d::UnitY()))
              .toRotationMatrix();
      const Eigen::Vector3d forward = attitude * Eigen::Vector3d::UnitY();
      const Eigen::Vector3d right = attitude * Eigen::Vector3d::UnitX();
      const Eigen::Vector3d down = -(attitude * Eigen::Vector3d::UnitZ());
      // (view direction, image right) per rig camera: image top points away from the rig.
      const std::array<std::pair<Eigen::Vector3d, Eigen::Vector3d>, kRigCameras> views{{
          {down, right},
          {std::cos(tilt) * down + std::sin(tilt) * forward, right},
          {std::cos(tilt) * down - std::sin(tilt) * forward, -right},
          {std::cos(tilt) * down - std::sin(tilt) * right, forward},
          {std::cos(tilt) * down + std::sin(tilt) * right, -forward},
      }};
      for (int c = 0; c < kRigCameras; ++c) {
        SurveyImage image;
        char name[64];
        std::snprintf(name, sizeof name, "%s_%04d.png", rigCameraName(c), station + 1);
        image.name = name;
        image.rig_camera = c;
        image.station = station;
        image.rotation = lookRotation(views[static_cast<std::size_t>(c)].first, views[static_cast<std::size_t>(c)].second);
        image.center = centre;
        survey.images.push_back(image);
      }
      ++station;
    }
  return survey;
}

}  // namespace aerial_lift
