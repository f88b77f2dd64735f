#include "aerial_lift/blocks/block_plan.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace {

constexpr int kMostBlocks = 1024;
constexpr double kSmallestBlockSide = 50.0;  // metres: a photo limit does not cut finer than this
constexpr int kRaysAcrossShorterSide = 24;   // a photo's rays on a grid this fine across its shorter side

// A photo's rays through a grid of its pixels (borders included) that meet the field box, and the
// ground-plan bounds of their parts inside it (no block outside them can be crossed).
struct PhotoRays {
  Eigen::Vector3d origin;
  std::vector<Eigen::Vector3d> directions;  // ENU
  Eigen::AlignedBox2d ground;
};

PhotoRays photoRays(const View& view, const SceneBox& field) {
  const Camera& camera = *view.camera;
  const int step = std::max(1, std::min(camera.width, camera.height) / kRaysAcrossShorterSide);
  std::vector<Eigen::Vector2d> pixels;
  auto positions = [step](int size) {
    std::vector<double> p;
    for (int k = 0; k < size; k += step) p.push_back(k + 0.5);
    if (p.back() < size - 0.5) p.push_back(size - 0.5);
    return p;
  };
  for (double y : positions(camera.height))
    for (double x : positions(camera.width)) pixels.emplace_back(x, y);
  PhotoRays rays;
  rays.origin = view.center;
  const Eigen::Matrix3d to_enu = view.rotation.transpose();
  for (const Eigen::Vector2d& n : camera.pixelsToNormalized(pixels)) {
    const Eigen::Vector3d d = (to_enu * Eigen::Vector3d(n.x(), n.y(), 1.0)).normalized();
    double t_near, t_far;
    if (!field.clip(rays.origin, d, t_near, t_far)) continue;
    rays.directions.push_back(d);
    rays.ground.extend((rays.origin + t_near * d).head<2>());
    rays.ground.extend((rays.origin + t_far * d).head<2>());
  }
  return rays;
}

bool crosses(const PhotoRays& rays, const SceneBox& box) {
  const Eigen::AlignedBox2d ground(box.min.head<2>(), box.max.head<2>());
  if (rays.directions.empty() || !ground.intersects(rays.ground)) return false;
  double t_near, t_far;
  for (const Eigen::Vector3d& d : rays.directions)
    if (box.clip(rays.origin, d, t_near, t_far)) return true;
  return false;
}

// The grid's blocks (cores, margin-grown boxes) and the photos (training and held-out) whose rays
// cross each box.
BlockPlan cut(const SceneBox& field, int columns, int rows, double margin_option,
              const std::vector<const View*>& photos, const std::vector<PhotoRays>& rays) {
  BlockPlan plan;
  plan.field_box = field;
  plan.columns = columns, plan.rows = rows;
  const Eigen::Vector3d extent = field.extent();
  const double cell_x = extent.x() / columns, cell_y = extent.y() / rows;
  plan.margin = margin_option >= 0 ? margin_option : 0.1 * std::min(cell_x, cell_y);
  plan.blocks.resize(std::size_t(columns) * rows);
  tbb::parallel_for(0, columns * rows, [&](int id) {
    Block& block = plan.blocks[id];
    block.id = id, block.column = id % columns, block.row = id / columns;
    block.core = field;
    block.core.min.x() = field.min.x() + block.column * cell_x;
    block.core.min.y() = field.min.y() + block.row * cell_y;
    // The last cell ends exactly on the field box (no rounding gap).
    block.core.max.x() = block.column + 1 == columns ? field.max.x() : field.min.x() + (block.column + 1) * cell_x;
    block.core.max.y() = block.row + 1 == rows ? field.max.y() : field.min.y() + (block.row + 1) * cell_y;
    block.box = block.core;
    for (int axis = 0; axis < 2; ++axis) {
      block.box.min[axis] = std::max(field.min[axis], block.core.min[axis] - plan.margin);
      block.box.max[axis] = std::min(field.max[axis], block.core.max[axis] + plan.margin);
    }
    for (std::size_t p = 0; p < photos.size(); ++p)
      if (crosses(rays[p], block.box)) (photos[p]->test ? block.test_photos : block.photos).push_back(photos[p]->name);
  });
  return plan;
}

}  // namespace

void validateBlockPlanOptions(const BlockPlanOptions& options) {
  if (!(options.block_size >= 0)) throw Error("the block size must be 0 (one block) or positive metres");
  if (options.max_photos < 0) throw Error("the photos per block must be 0 (no limit) or positive");
}

BlockPlan planBlocks(const Scene& scene, const SceneBox& field_box, const BlockPlanOptions& options) {
  validateBlockPlanOptions(options);
  std::vector<const View*> photos;
  for (const View& view : scene.views()) photos.push_back(&view);
  std::vector<PhotoRays> rays(photos.size());
  tbb::parallel_for(std::size_t(0), photos.size(), [&](std::size_t p) { rays[p] = photoRays(*photos[p], field_box); });

  const Eigen::Vector3d extent = field_box.extent();
  auto cells = [&](double length) {
    return options.block_size > 0 ? std::max(1.0, std::ceil(length / options.block_size - 1e-9)) : 1.0;
  };
  if (cells(extent.x()) * cells(extent.y()) > kMostBlocks)
    throw Error("blocks of " + std::to_string(options.block_size) + " m over " + std::to_string(extent.x()) + " x " +
                std::to_string(extent.y()) + " m would be more than " + std::to_string(kMostBlocks));
  int columns = static_cast<int>(cells(extent.x())), rows = static_cast<int>(cells(extent.y()));
  BlockPlan plan = cut(field_box, columns, rows, options.margin, photos, rays);
  plan.options = options;
  auto crowded = [&](const BlockPlan& p) {
    std::vector<int> over;
    for (const Block& block : p.blocks)
      if (options.max_photos > 0 && static_cast<int>(block.photos.size()) > options.max_photos) over.push_back(block.id);
    return over;
  };
  // Finer, one more column or row at a time (across the longer cell side), while a block has too
  // many photos, down to kSmallestBlockSide: photos that see much of the box stay in many blocks.
  for (std::vector<int> over = crowded(plan); !over.empty(); over = crowded(plan)) {
    const bool wider = extent.x() / columns >= extent.y() / rows;
    const int next_columns = columns + (wider ? 1 : 0), next_rows = rows + (wider ? 0 : 1);
    if (next_columns * next_rows > kMostBlocks ||
        std::min(extent.x() / next_columns, extent.y() / next_rows) < kSmallestBlockSide) {
      plan.over_photo_limit = over;
      break;
    }
    columns = next_columns, rows = next_rows;
    plan = cut(field_box, columns, rows, options.margin, photos, rays);
    plan.options = options;
  }
  return plan;
}

int BlockPlan::coreBlockAt(double x, double y) const {
  if (!(x >= field_box.min.x() && x <= field_box.max.x() && y >= field_box.min.y() && y <= field_box.max.y())) return -1;
  const Eigen::Vector3d extent = field_box.extent();
  int column = std::min(columns - 1, static_cast<int>((x - field_box.min.x()) / (extent.x() / columns)));
  int row = std::min(rows - 1, static_cast<int>((y - field_box.min.y()) / (extent.y() / rows)));
  // The division may land one cell off next to a boundary; the cores' own bounds decide.
  const auto& core = [&](int c, int r) -> const SceneBox& { return blocks[std::size_t(r) * columns + c].core; };
  while (column > 0 && x < core(column, row).min.x()) --column;
  while (column + 1 < columns && x >= core(column, row).max.x()) ++column;
  while (row > 0 && y < core(column, row).min.y()) --row;
  while (row + 1 < rows && y >= core(column, row).max.y()) ++row;
  return row * columns + column;
}

nlohmann::json BlockPlan::toJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const Block& block : blocks)
    list.push_back({{"id", block.id},
                    {"column", block.column},
                    {"row", block.row},
                    {"core", block.core.toJson()},
                    {"box", block.box.toJson()},
                    {"photos", block.photos},
                    {"test_photos", block.test_photos}});
  return {{"format", 1},
          {"options", {{"block_size_m", options.block_size}, {"max_photos", options.max_photos}, {"margin_m", options.margin}}},
          {"field_box", field_box.toJson()},
          {"columns", columns},
          {"rows", rows},
          {"margin_m", margin},
          {"over_photo_limit", over_photo_limit},
          {"blocks", list}};
}

BlockPlan BlockPlan::fromJson(const nlohmann::json& json) {
  BlockPlan plan;
  const nlohmann::json& options = json.at("options");
  plan.options.block_size = options.at("block_size_m").get<double>();
  plan.options.max_photos = options.at("max_photos").get<int>();
  plan.options.margin = options.at("margin_m").get<double>();
  plan.field_box = SceneBox::fromJson(json.at("field_box"));
  plan.columns = json.at("columns").get<int>();
  plan.rows = json.at("rows").get<int>();
  plan.margin = json.at("margin_m").get<double>();
  plan.over_photo_limit = json.value("over_photo_limit", std::vector<int>{});
  for (const auto& b : json.at("blocks")) {
    Block block;
    block.id = b.at("id").get<int>();
    block.column = b.at("column").get<int>();
    block.row = b.at("row").get<int>();
    block.core = SceneBox::fromJson(b.at("core"));
    block.box = SceneBox::fromJson(b.at("box"));
    block.photos = b.at("photos").get<std::vector<std::string>>();
    block.test_photos = b.value("test_photos", std::vector<std::string>{});
    plan.blocks.push_back(std::move(block));
  }
  return plan;
}

std::filesystem::path blockPlanPath(const std::filesystem::path& run_folder) { return run_folder / "blocks.json"; }

BlockPlan readBlockPlan(const std::filesystem::path& file) {
  const nlohmann::json json = readJsonFile(file);
  try {
    return BlockPlan::fromJson(json);
  } catch (const nlohmann::json::exception& e) {
    throw fileError(file, std::string("malformed block plan: ") + e.what());
  }
}

}  // namespace aerial_lift
