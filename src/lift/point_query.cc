#include "aerial_lift/lift/point_query.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/fusion/view_projection.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace {

constexpr std::size_t kChunk = 1 << 16;

// Inside the image of at least one camera, in front of it.
bool seen(const Eigen::Vector3d& point, const std::vector<const View*>& cameras, std::size_t& hint) {
  Projection projection;
  for (std::size_t k = 0; k < cameras.size(); ++k) {
    const std::size_t v = (hint + k) % cameras.size();
    if (project(*cameras[v], point, projection)) {
      hint = v;  // neighbouring points are usually seen by the same camera
      return true;
    }
  }
  return false;
}

}  // namespace

PointQuery::PointQuery(const TrainedFields& fields, std::vector<const View*> cameras, PointSource& source)
    : fields_(fields), cameras_(std::move(cameras)), source_(source), progress_("query", source.count(), "points") {
  if (!fields.semantic) throw Error("querying points needs the semantic stage (aerial_lift train --stage semantic)");
}

bool PointQuery::read(std::size_t max_points, PointChunk& chunk) {
  const auto start = std::chrono::steady_clock::now();
  const bool more = source_.read(std::min(max_points, kChunk), chunk);
  if (more) label(chunk);
  statistics_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!more) progress_.finish();
  return more;
}

void PointQuery::label(PointChunk& chunk) {
  const TrainedFields& fields = fields_;
  const int building = fields.building_class;
  const std::size_t n = chunk.size();
  std::vector<float> positions(3 * n);
  std::vector<std::uint8_t> usable(n, 0);
  std::vector<std::uint8_t> unseen(n, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const auto& range) {
    std::size_t hint = 0;
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      const Eigen::Vector3f p = fields.box.normalize(chunk.positions[i]);
      for (int a = 0; a < 3; ++a) positions[3 * i + a] = p[a];
      const bool inside = (p.array() >= 0.0f).all() && (p.array() <= 1.0f).all();
      if (!seen(chunk.positions[i], cameras_, hint)) {
        unseen[i] = 1;
      } else if (inside && fields.occupancy->occupied(p.data())) {
        usable[i] = 1;
      }
    }
  });
  RadianceField::Geometry geometry;
  fields.radiance->evaluateGeometry(positions.data(), n, geometry, nullptr);
  Eigen::MatrixXf input, logits;
  fields.semantic->forward(positions.data(), geometry.features, input, logits, nullptr);
  chunk.classes.assign(n, 0);
  chunk.building_ids.assign(n, 0);
  chunk.confidences.assign(n, 0);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    if (!usable[i]) return;
    const auto column = logits.col(static_cast<Eigen::Index>(i));
    const Eigen::VectorXf e = (column.array() - column.maxCoeff()).exp();
    Eigen::Index label;
    const float confidence = e.maxCoeff(&label) / e.sum();
    chunk.classes[i] = static_cast<std::uint8_t>(label);
    chunk.confidences[i] = static_cast<std::uint8_t>(confidence * 255.0f + 0.5f);
  });
  // The instance field only where the semantic field says building.
  if (fields.instance) {
    std::vector<std::size_t> buildings;
    for (std::size_t i = 0; i < n; ++i)
      if (usable[i] && chunk.classes[i] == building) buildings.push_back(i);
    const auto m = static_cast<Eigen::Index>(buildings.size());
    std::vector<float> building_positions(3 * buildings.size());
    Eigen::MatrixXf building_features(geometry.features.rows(), m), instance_outputs;
    for (Eigen::Index k = 0; k < m; ++k) {
      const std::size_t i = buildings[static_cast<std::size_t>(k)];
      std::copy_n(&positions[3 * i], 3, &building_positions[3 * static_cast<std::size_t>(k)]);
      building_features.col(k) = geometry.features.col(static_cast<Eigen::Index>(i));
    }
    fields.instance->forward(building_positions.data(), building_features, input, instance_outputs, nullptr);
    tbb::parallel_for(Eigen::Index(0), m, [&](Eigen::Index k) {
      chunk.building_ids[buildings[static_cast<std::size_t>(k)]] = fields.instanceId(
          instance_outputs.col(k).data(), Eigen::Map<const Eigen::Vector3f>(&building_positions[3 * static_cast<std::size_t>(k)]));
    });
  }
  for (std::size_t i = 0; i < n; ++i) {
    statistics_.unseen += unseen[i];
    statistics_.off_surface += !unseen[i] && !usable[i];
    statistics_.labelled += usable[i];
  }
  statistics_.points += n;
  progress_.advance(n);
}

}  // namespace aerial_lift
