#include "aerial_lift/scene/sparse_model.h"

#include <cmath>

namespace aerial_lift {
namespace {

bool near(double a, double b, double tolerance) { return std::abs(a - b) <= tolerance; }

template <typename Vector>
bool nearVector(const Vector& a, const Vector& b, double tolerance) {
  return (a - b).cwiseAbs().maxCoeff() <= tolerance;
}

bool fail(std::string* difference, const std::string& what) {
  if (difference) *difference = what;
  return false;
}

}  // namespace

bool sameModel(const SparseModel& a, const SparseModel& b, double tolerance,
               std::string* difference) {
  if (a.cameras.size() != b.cameras.size()) return fail(difference, "camera count");
  if (a.images.size() != b.images.size()) return fail(difference, "image count");
  if (a.points.size() != b.points.size()) return fail(difference, "point count");
  for (const auto& [id, ca] : a.cameras) {
    const auto it = b.cameras.find(id);
    if (it == b.cameras.end()) return fail(difference, "camera " + std::to_string(id) + " missing");
    const Camera& cb = it->second;
    if (ca.model != cb.model || ca.width != cb.width || ca.height != cb.height ||
        ca.params.size() != cb.params.size())
      return fail(difference, "camera " + std::to_string(id));
    for (std::size_t k = 0; k < ca.params.size(); ++k)
      if (!near(ca.params[k], cb.params[k], tolerance))
        return fail(difference, "camera " + std::to_string(id) + " parameter " + std::to_string(k));
  }
  for (const auto& [id, ia] : a.images) {
    const auto it = b.images.find(id);
    if (it == b.images.end()) return fail(difference, "image " + std::to_string(id) + " missing");
    const Image& ib = it->second;
    if (ia.name != ib.name || ia.camera_id != ib.camera_id ||
        !nearVector(ia.rotation.coeffs(), ib.rotation.coeffs(), tolerance) ||
        !nearVector(ia.translation, ib.translation, tolerance) ||
        ia.observations.size() != ib.observations.size())
      return fail(difference, "image " + std::to_string(id));
    for (std::size_t k = 0; k < ia.observations.size(); ++k)
      if (!nearVector(ia.observations[k].xy, ib.observations[k].xy, tolerance) ||
          ia.observations[k].point3D_id != ib.observations[k].point3D_id)
        return fail(difference, "image " + std::to_string(id) + " observation " + std::to_string(k));
  }
  for (const auto& [id, pa] : a.points) {
    const auto it = b.points.find(id);
    if (it == b.points.end()) return fail(difference, "point " + std::to_string(id) + " missing");
    const Point3D& pb = it->second;
    if (!nearVector(pa.xyz, pb.xyz, tolerance) || pa.color != pb.color ||
        !near(pa.error, pb.error, tolerance) || pa.track.size() != pb.track.size())
      return fail(difference, "point " + std::to_string(id));
    for (std::size_t k = 0; k < pa.track.size(); ++k)
      if (pa.track[k].image_id != pb.track[k].image_id ||
          pa.track[k].point2D_index != pb.track[k].point2D_index)
        return fail(difference, "point " + std::to_string(id) + " track " + std::to_string(k));
  }
  return true;
}

double meanReprojectionError(const SparseModel& model) {
  double sum = 0;
  for (const auto& [id, point] : model.points) sum += point.error * static_cast<double>(point.track.size());
  const std::size_t observations = observationCount(model);
  return observations ? sum / static_cast<double>(observations) : 0.0;
}

std::size_t observationCount(const SparseModel& model) {
  std::size_t observations = 0;
  for (const auto& [id, point] : model.points) observations += point.track.size();
  return observations;
}

}  // namespace aerial_lift
