#include "aerial_lift/synth/label_noise.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <set>
#include <tuple>
#include <unordered_map>

#include <opencv2/imgproc.hpp>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/synth/city_mesh.h"
#include "aerial_lift/synth/hash_random.h"
#include "aerial_lift/synth/procedural_noise.h"

namespace aerial_lift {
namespace {

using nlohmann::json;

// Sub-keys of the per-view draws.
enum : std::uint64_t { kRoofDraw = 1, kCarDraw, kTreeDraw, kJitterX, kJitterY, kPatchWeights, kMergeDraw,
                       kPieceDraw, kGroundSeeds, kGroundWarp, kIdShuffle, kFacetDraw, kMissingDraw };

bool isRoofSurface(std::uint8_t surface) {
  return surface == static_cast<std::uint8_t>(SurfaceKind::Roof) ||
         surface == static_cast<std::uint8_t>(SurfaceKind::RoofStructure);
}

// Pixel indices (row-major) grouped by an id.
using PixelGroups = std::map<std::uint32_t, std::vector<int>>;

// Connected patches (4-neighbour) of `pixels` grown from random seeds by a noisy Dijkstra front,
// `target` pixels in all; returns the chosen pixel indices.
std::vector<int> growPatches(const std::vector<int>& pixels, int width, int height, std::size_t target,
                             int patches, std::uint64_t key) {
  // Local index over the bounding box of the region.
  int x0 = width, y0 = height, x1 = -1, y1 = -1;
  for (int p : pixels) x0 = std::min(x0, p % width), x1 = std::max(x1, p % width), y0 = std::min(y0, p / width), y1 = std::max(y1, p / width);
  const int bw = x1 - x0 + 1, bh = y1 - y0 + 1;
  std::vector<std::int8_t> state(static_cast<std::size_t>(bw) * bh, -1);  // -1 outside, 0 free, 1 taken
  for (int p : pixels) state[static_cast<std::size_t>((p / width - y0) * bw + (p % width - x0))] = 0;
  const std::uint64_t weight_key = hashKey({key, kPatchWeights});
  auto weight = [&](int lx, int ly) {
    const double n = valueNoise2(weight_key, (lx + x0) / 9.0, (ly + y0) / 9.0);
    return 0.3 + 2.7 * (0.5 + 0.5 * n);
  };
  KeyedRandom rng(key);
  std::vector<int> chosen;
  const std::size_t per_patch = std::max<std::size_t>(1, target / static_cast<std::size_t>(std::max(1, patches)));
  for (int attempt = 0; attempt < patches + 6 && chosen.size() < target; ++attempt) {
    // A random free pixel of the region as the seed.
    std::vector<int> free;
    for (int p : pixels)
      if (state[static_cast<std::size_t>((p / width - y0) * bw + (p % width - x0))] == 0) free.push_back(p);
    if (free.empty()) break;
    const int seed = free[static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(free.size()) - 1))];
    const std::size_t goal = std::min(target, chosen.size() + per_patch);
    using Entry = std::pair<double, int>;  // (distance, local index)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> front;
    std::vector<double> distance(state.size(), std::numeric_limits<double>::infinity());
    const int start = (seed / width - y0) * bw + (seed % width - x0);
    distance[static_cast<std::size_t>(start)] = 0;
    front.push({0.0, start});
    while (!front.empty() && chosen.size() < goal) {
      const auto [d, local] = front.top();
      front.pop();
      if (state[static_cast<std::size_t>(local)] != 0 || d > distance[static_cast<std::size_t>(local)]) continue;
      state[static_cast<std::size_t>(local)] = 1;
      const int lx = local % bw, ly = local / bw;
      chosen.push_back((ly + y0) * width + (lx + x0));
      const int neighbours[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& n : neighbours) {
        const int nx = lx + n[0], ny = ly + n[1];
        if (nx < 0 || ny < 0 || nx >= bw || ny >= bh) continue;
        const int next = ny * bw + nx;
        if (state[static_cast<std::size_t>(next)] != 0) continue;
        const double nd = d + weight(nx, ny);
        if (nd < distance[static_cast<std::size_t>(next)]) {
          distance[static_cast<std::size_t>(next)] = nd;
          front.push({nd, next});
        }
      }
    }
  }
  return chosen;
}

// labels(y, x) ← labels(y + dy, x + dx) with a smooth random displacement field of at most
// `pixels` in each axis, so that borders move by up to that much and interiors stay.
template <typename T>
cv::Mat_<T> jitterBorders(const cv::Mat_<T>& labels, int pixels, std::uint64_t key) {
  if (pixels <= 0) return labels.clone();
  cv::Mat_<T> out(labels.size());
  const std::uint64_t kx = hashKey({key, kJitterX}), ky = hashKey({key, kJitterY});
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      const double nx = valueNoise2(kx, x / 5.0, y / 5.0), ny = valueNoise2(ky, x / 5.0, y / 5.0);
      const int dx = static_cast<int>(std::lround(std::clamp(1.8 * nx, -1.0, 1.0) * pixels));
      const int dy = static_cast<int>(std::lround(std::clamp(1.8 * ny, -1.0, 1.0) * pixels));
      out(y, x) = labels(std::clamp(y + dy, 0, labels.rows - 1), std::clamp(x + dx, 0, labels.cols - 1));
    }
  return out;
}

// A building's pixels cut along its facets and height steps: 4-neighbour regions in which
// neighbouring pixels' normals agree within 15 degrees and their depths within 0.5 m. Regions of
// fewer than max(12, 2 %) pixels join the region they share the longest border with, so that a
// facet cut leaves no crumbs.
std::vector<std::vector<int>> facetPieces(const std::vector<int>& pixels, const CityViewTruth& truth) {
  const int width = truth.classes.cols;
  std::unordered_map<int, int> slot;  // pixel -> index in `pixels`
  for (std::size_t k = 0; k < pixels.size(); ++k) slot.emplace(pixels[k], static_cast<int>(k));
  auto similar = [&](int a, int b) {
    const cv::Vec3f na = truth.normals(a / width, a % width), nb = truth.normals(b / width, b % width);
    return na.dot(nb) > std::cos(15.0 * M_PI / 180.0) &&
           std::abs(truth.depth(a / width, a % width) - truth.depth(b / width, b % width)) < 0.5f;
  };
  auto neighbours = [&](int p, auto&& visit) {
    const int x = p % width;
    for (int q : {p - width, p + width, x > 0 ? p - 1 : -1, x + 1 < width ? p + 1 : -1})
      if (q >= 0) {
        const auto found = slot.find(q);
        if (found != slot.end()) visit(found->second);
      }
  };
  std::vector<int> region(pixels.size(), -1);
  int regions = 0;
  for (std::size_t start = 0; start < pixels.size(); ++start) {
    if (region[start] >= 0) continue;
    std::vector<int> stack{static_cast<int>(start)};
    region[start] = regions;
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      neighbours(pixels[static_cast<std::size_t>(k)], [&](int other) {
        if (region[static_cast<std::size_t>(other)] < 0 && similar(pixels[static_cast<std::size_t>(k)], pixels[static_cast<std::size_t>(other)]))
          region[static_cast<std::size_t>(other)] = regions, stack.push_back(other);
      });
    }
    ++regions;
  }
  std::vector<std::size_t> size(static_cast<std::size_t>(regions), 0);
  for (int r : region) ++size[static_cast<std::size_t>(r)];
  const std::size_t crumb = std::max<std::size_t>(12, pixels.size() / 50);
  std::vector<int> parent(static_cast<std::size_t>(regions));
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int r) {
    while (parent[static_cast<std::size_t>(r)] != r) r = parent[static_cast<std::size_t>(r)];
    return r;
  };
  std::vector<int> order(static_cast<std::size_t>(regions));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return size[static_cast<std::size_t>(a)] < size[static_cast<std::size_t>(b)]; });
  for (int r : order) {
    if (size[static_cast<std::size_t>(root(r))] >= crumb) continue;
    std::map<int, int> border;
    for (std::size_t k = 0; k < pixels.size(); ++k)
      if (root(region[k]) == root(r))
        neighbours(pixels[k], [&](int other) {
          const int o = root(region[static_cast<std::size_t>(other)]);
          if (o != root(r)) ++border[o];
        });
    if (border.empty()) continue;
    const int into = std::max_element(border.begin(), border.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
    size[static_cast<std::size_t>(into)] += size[static_cast<std::size_t>(root(r))];
    parent[static_cast<std::size_t>(root(r))] = into;
  }
  std::map<int, std::vector<int>> grouped;
  for (std::size_t k = 0; k < pixels.size(); ++k) grouped[root(region[k])].push_back(pixels[k]);
  std::vector<std::vector<int>> pieces;
  for (auto& [r, members] : grouped) pieces.push_back(std::move(members));
  return pieces;
}

// Double-checks a JSON object's keys against the known ones.
void requireKnownKeys(const json& object, const std::set<std::string>& known, const std::string& where,
                      const std::string& source) {
  if (!object.is_object())
    throw fileError(source, where.empty() ? "the document must be a JSON object" : "\"" + where + "\" must be a JSON object");
  for (const auto& [key, value] : object.items())
    if (!known.count(key))
      throw fileError(source, "unknown key \"" + (where.empty() ? key : where + "." + key) + "\"");
}

double readNumber(const json& object, const std::string& key, const std::string& where, double low, double high,
                  double fallback, const std::string& source) {
  const auto found = object.find(key);
  if (found == object.end()) return fallback;
  const std::string name = where + "." + key;
  if (!found->is_number()) throw fileError(source, "\"" + name + "\" must be a number");
  const double value = found->get<double>();
  if (!std::isfinite(value) || value < low || value > high)
    throw fileError(source, "\"" + name + "\" must lie in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
  return value;
}

int readInteger(const json& object, const std::string& key, const std::string& where, int low, int high, int fallback,
                const std::string& source) {
  const auto found = object.find(key);
  if (found == object.end()) return fallback;
  const std::string name = where + "." + key;
  if (!found->is_number_integer()) throw fileError(source, "\"" + name + "\" must be an integer");
  const auto value = found->get<std::int64_t>();
  if (value < low || value > high)
    throw fileError(source, "\"" + name + "\" must lie in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
  return static_cast<int>(value);
}

// A [min, max] pair.
template <typename T>
std::pair<T, T> readRange(const json& object, const std::string& key, const std::string& where, T low, T high,
                          std::pair<T, T> fallback, const std::string& source) {
  const auto found = object.find(key);
  if (found == object.end()) return fallback;
  const std::string name = where + "." + key;
  const bool integral = std::is_integral_v<T>;
  if (!found->is_array() || found->size() != 2 ||
      !std::all_of(found->begin(), found->end(), [&](const json& v) { return integral ? v.is_number_integer() : v.is_number(); }))
    throw fileError(source, "\"" + name + "\" must be [min, max] (" + (integral ? "integers" : "numbers") + ")");
  const T a = (*found)[0].get<T>(), b = (*found)[1].get<T>();
  if (!(a >= low && b <= high && a <= b))
    throw fileError(source, "\"" + name + "\" must satisfy " + std::to_string(low) + " <= min <= max <= " + std::to_string(high));
  return {a, b};
}

}  // namespace

double LabelNoiseModel::confusionProbability(double a, bool grey_flat_roof) const {
  const double p = p_max * std::clamp((a - a0) / (a1 - a0), 0.0, 1.0);
  return grey_flat_roof ? p : p * other_roof_factor;
}

int LabelNoiseModel::samPieces(double a) const {
  return std::min(sam_max_pieces, 1 + static_cast<int>(std::floor(a / sam_piece_area)));
}

json LabelNoiseModel::toJson() const {
  return {{"roof_confusion", {{"p_max", p_max}, {"a0", a0}, {"a1", a1}, {"other_roof_factor", other_roof_factor},
                              {"coverage", {coverage_min, coverage_max}}, {"max_patches", max_patches}}},
          {"cars", {{"miss_probability", car_miss_probability}}},
          {"trees", {{"morphology_px", {tree_morphology_min_px, tree_morphology_max_px}}}},
          {"borders", {{"jitter_px", border_jitter_px}}},
          {"sam", {{"style", sam_style}, {"piece_area", sam_piece_area}, {"max_pieces", sam_max_pieces},
                   {"merge_touching_probability", sam_merge_probability}, {"ground_patch_px", sam_ground_patch_px},
                   {"facet_cut_probability", sam_facet_cut_probability},
                   {"missing_probability", sam_missing_probability},
                   {"missing_fraction", {sam_missing_min, sam_missing_max}}}}};
}

LabelNoiseModel LabelNoiseModel::fromJson(const json& document, const std::string& source) {
  requireKnownKeys(document, {"roof_confusion", "cars", "trees", "borders", "sam"}, "", source);
  LabelNoiseModel m;
  const json empty = json::object();
  auto group = [&](const char* name, const std::set<std::string>& keys) -> const json& {
    const auto found = document.find(name);
    if (found == document.end()) return empty;
    requireKnownKeys(*found, keys, name, source);
    return *found;
  };
  const json& roof = group("roof_confusion", {"p_max", "a0", "a1", "other_roof_factor", "coverage", "max_patches"});
  m.p_max = readNumber(roof, "p_max", "roof_confusion", 0, 1, m.p_max, source);
  m.a0 = readNumber(roof, "a0", "roof_confusion", 0, 1, m.a0, source);
  m.a1 = readNumber(roof, "a1", "roof_confusion", 0, 1, m.a1, source);
  if (!(m.a1 > m.a0)) throw fileError(source, "\"roof_confusion.a1\" must be greater than \"roof_confusion.a0\"");
  m.other_roof_factor = readNumber(roof, "other_roof_factor", "roof_confusion", 0, 1, m.other_roof_factor, source);
  std::tie(m.coverage_min, m.coverage_max) =
      readRange<double>(roof, "coverage", "roof_confusion", 0.0, 1.0, {m.coverage_min, m.coverage_max}, source);
  m.max_patches = readInteger(roof, "max_patches", "roof_confusion", 1, 16, m.max_patches, source);
  const json& cars = group("cars", {"miss_probability"});
  m.car_miss_probability = readNumber(cars, "miss_probability", "cars", 0, 1, m.car_miss_probability, source);
  const json& trees = group("trees", {"morphology_px"});
  std::tie(m.tree_morphology_min_px, m.tree_morphology_max_px) =
      readRange<int>(trees, "morphology_px", "trees", 0, 8, {m.tree_morphology_min_px, m.tree_morphology_max_px}, source);
  const json& borders = group("borders", {"jitter_px"});
  m.border_jitter_px = readInteger(borders, "jitter_px", "borders", 0, 4, m.border_jitter_px, source);
  const json& sam = group("sam", {"style", "piece_area", "max_pieces", "merge_touching_probability", "ground_patch_px",
                                  "facet_cut_probability", "missing_probability", "missing_fraction"});
  if (sam.contains("style")) {
    const json& style = sam["style"];
    const auto& names = samStyleNames();
    if (!style.is_string() || std::find(names.begin(), names.end(), style.get<std::string>()) == names.end())
      throw fileError(source, "\"sam.style\" must be one of the SAM style names");
    m = m.withSamStyle(style.get<std::string>());
  }
  m.sam_piece_area = readNumber(sam, "piece_area", "sam", 1e-4, 1, m.sam_piece_area, source);
  m.sam_max_pieces = readInteger(sam, "max_pieces", "sam", 1, 64, m.sam_max_pieces, source);
  m.sam_merge_probability = readNumber(sam, "merge_touching_probability", "sam", 0, 1, m.sam_merge_probability, source);
  m.sam_ground_patch_px = readInteger(sam, "ground_patch_px", "sam", 4, 4096, m.sam_ground_patch_px, source);
  m.sam_facet_cut_probability =
      readNumber(sam, "facet_cut_probability", "sam", 0, 1, m.sam_facet_cut_probability, source);
  m.sam_missing_probability = readNumber(sam, "missing_probability", "sam", 0, 1, m.sam_missing_probability, source);
  std::tie(m.sam_missing_min, m.sam_missing_max) =
      readRange<double>(sam, "missing_fraction", "sam", 0.0, 0.9, {m.sam_missing_min, m.sam_missing_max}, source);
  return m;
}

LabelNoiseModel LabelNoiseModel::fromJsonFile(const std::filesystem::path& path) {
  requireReadableFile(path);
  return fromJson(readJsonFile(path), path.string());
}

const std::vector<std::string>& samStyleNames() {
  static const std::vector<std::string> names{"default", "pieces", "ridges", "merged", "partial", "heavy"};
  return names;
}

LabelNoiseModel LabelNoiseModel::withSamStyle(const std::string& style) const {
  const auto& names = samStyleNames();
  if (std::find(names.begin(), names.end(), style) == names.end())
    throw Error("unknown SAM style \"" + style + "\" (use default, pieces, ridges, merged, partial or heavy)");
  const LabelNoiseModel defaults;
  LabelNoiseModel m = *this;
  m.sam_style = style;
  m.sam_piece_area = defaults.sam_piece_area;
  m.sam_max_pieces = defaults.sam_max_pieces;
  m.sam_merge_probability = defaults.sam_merge_probability;
  m.sam_facet_cut_probability = defaults.sam_facet_cut_probability;
  m.sam_missing_probability = defaults.sam_missing_probability;
  const bool heavy = style == "heavy";
  if (heavy || style == "pieces") m.sam_piece_area = 0.01, m.sam_max_pieces = 12;
  if (heavy || style == "ridges") m.sam_facet_cut_probability = 0.75;
  if (heavy || style == "merged") m.sam_merge_probability = 0.2;  // a touching pair: 1 - 0.8^2 = 36 %
  if (heavy || style == "partial") m.sam_missing_probability = 1.0 / 3.0;
  return m;
}

std::uint64_t cameraNoiseKey(const std::string& name, int width, int height, double fx, double fy, double cx,
                             double cy, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  std::vector<std::int64_t> values{width, height};
  for (double v : {fx, fy, cx, cy}) values.push_back(std::llround(v * 1e3));
  for (int k = 0; k < 9; ++k) values.push_back(std::llround(rotation(k / 3, k % 3) * 1e6));
  for (int k = 0; k < 3; ++k) values.push_back(std::llround(translation[k] * 1e4));
  return hashBytes(values.data(), values.size() * sizeof(std::int64_t), hashString(name));
}

std::map<std::uint16_t, double> visibleRoofFractions(const CityViewTruth& truth) {
  std::map<std::uint16_t, double> fractions;
  const double total = static_cast<double>(truth.buildings.total());
  for (int y = 0; y < truth.buildings.rows; ++y)
    for (int x = 0; x < truth.buildings.cols; ++x) {
      const std::uint16_t id = truth.buildings(y, x);
      if (id != 0 && isRoofSurface(truth.surfaces(y, x))) fractions[id] += 1.0 / total;
    }
  return fractions;
}

cv::Mat1b simulateSemanticLabels(const CityViewTruth& truth, const std::vector<std::uint8_t>& grey_flat_roof,
                                 const LabelNoiseModel& model, std::uint64_t seed, std::uint64_t camera_key) {
  const int width = truth.classes.cols, height = truth.classes.rows;
  const std::uint64_t view_key = hashKey(seed, RandomStream::SemanticNoise, {camera_key});
  cv::Mat1b labels = truth.classes.clone();
  PixelGroups roofs, cars, trees;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int p = y * width + x;
      const std::uint8_t c = truth.classes(y, x);
      if (c == synth_class::kBuilding && isRoofSurface(truth.surfaces(y, x))) roofs[truth.buildings(y, x)].push_back(p);
      else if (c == synth_class::kCar) cars[static_cast<std::uint32_t>(truth.parts(y, x))].push_back(p);
      else if (c == synth_class::kTree) trees[static_cast<std::uint32_t>(truth.parts(y, x))].push_back(p);
    }
  const double total = static_cast<double>(width) * height;
  // Large roofs labelled ground.
  for (const auto& [id, pixels] : roofs) {
    KeyedRandom rng(hashKey({view_key, kRoofDraw, id}));
    const bool grey = id < grey_flat_roof.size() && grey_flat_roof[id] != 0;
    if (!rng.bernoulli(model.confusionProbability(pixels.size() / total, grey))) continue;
    const double coverage = rng.uniform(model.coverage_min, model.coverage_max);
    const int patches = rng.uniformInt(1, model.max_patches);
    const auto target = static_cast<std::size_t>(std::lround(coverage * pixels.size()));
    for (int p : growPatches(pixels, width, height, target, patches, rng.next())) labels(p / width, p % width) = synth_class::kGround;
  }
  // Missed cars.
  for (const auto& [id, pixels] : cars) {
    KeyedRandom rng(hashKey({view_key, kCarDraw, id}));
    if (rng.bernoulli(model.car_miss_probability))
      for (int p : pixels) labels(p / width, p % width) = synth_class::kGround;
  }
  // Tree crowns dilated or eroded.
  const cv::Mat1b before_trees = labels.clone();
  for (const auto& [id, pixels] : trees) {
    KeyedRandom rng(hashKey({view_key, kTreeDraw, id}));
    const int radius = rng.uniformInt(model.tree_morphology_min_px, model.tree_morphology_max_px);
    const bool dilate = rng.bernoulli(0.5);
    if (radius == 0) continue;
    int x0 = width, y0 = height, x1 = -1, y1 = -1;
    for (int p : pixels) x0 = std::min(x0, p % width), x1 = std::max(x1, p % width), y0 = std::min(y0, p / width), y1 = std::max(y1, p / width);
    const cv::Rect box = cv::Rect(x0 - radius - 1, y0 - radius - 1, x1 - x0 + 2 * radius + 3, y1 - y0 + 2 * radius + 3) &
                         cv::Rect(0, 0, width, height);
    cv::Mat1b mask = cv::Mat1b::zeros(box.size());
    for (int p : pixels) mask(p / width - box.y, p % width - box.x) = 255;
    cv::Mat1b changed;
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
    if (dilate) {
      cv::dilate(mask, changed, kernel);
      for (int y = 0; y < box.height; ++y)
        for (int x = 0; x < box.width; ++x)
          if (changed(y, x) && !mask(y, x) && truth.classes(y + box.y, x + box.x) != synth_class::kUnlabelled)
            labels(y + box.y, x + box.x) = synth_class::kTree;
    } else {
      cv::erode(mask, changed, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, 0);
      // The eroded rim takes the label of the nearest pixel that is not this tree.
      for (int y = 0; y < box.height; ++y)
        for (int x = 0; x < box.width; ++x) {
          if (!mask(y, x) || changed(y, x)) continue;
          std::uint8_t replacement = synth_class::kGround;
          int best = std::numeric_limits<int>::max();
          for (int dy = -radius - 2; dy <= radius + 2; ++dy)
            for (int dx = -radius - 2; dx <= radius + 2; ++dx) {
              const int gx = x + box.x + dx, gy = y + box.y + dy;
              if (gx < 0 || gy < 0 || gx >= width || gy >= height || dx * dx + dy * dy >= best) continue;
              if (truth.classes(gy, gx) == synth_class::kTree || truth.classes(gy, gx) == synth_class::kUnlabelled) continue;
              best = dx * dx + dy * dy;
              replacement = before_trees(gy, gx);
            }
          labels(y + box.y, x + box.x) = replacement;
        }
    }
  }
  return jitterBorders(labels, model.border_jitter_px, view_key);
}

cv::Mat1w simulateSamMasks(const CityViewTruth& truth, const LabelNoiseModel& model, std::uint64_t seed,
                           std::uint64_t camera_key) {
  const int width = truth.classes.cols, height = truth.classes.rows;
  const std::uint64_t view_key = hashKey(seed, RandomStream::SamMasks, {camera_key});
  cv::Mat1i ids = cv::Mat1i::zeros(height, width);
  int next_id = 1;

  // Ground: patches of warped Voronoi cells, separately per ground zone.
  {
    KeyedRandom rng(hashKey({view_key, kGroundSeeds}));
    const double g = model.sam_ground_patch_px;
    const int count = std::max(4, static_cast<int>(std::lround(static_cast<double>(width) * height / (g * g))));
    std::vector<Eigen::Vector2d> seeds;
    for (int k = 0; k < count; ++k) seeds.emplace_back(rng.uniform(0, width), rng.uniform(0, height));
    const std::uint64_t wx = hashKey({view_key, kGroundWarp, 0}), wy = hashKey({view_key, kGroundWarp, 1});
    std::map<std::pair<int, int>, int> patch_ids;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        if (truth.classes(y, x) != synth_class::kGround) continue;
        const Eigen::Vector2d q(x + 0.6 * g * fractalNoise2(wx, x, y, 1.5 / g, 2), y + 0.6 * g * fractalNoise2(wy, x, y, 1.5 / g, 2));
        int best = 0;
        for (int k = 1; k < count; ++k)
          if ((seeds[k] - q).squaredNorm() < (seeds[best] - q).squaredNorm()) best = k;
        const auto key = std::make_pair(static_cast<int>(truth.surfaces(y, x)), best);
        auto [it, inserted] = patch_ids.try_emplace(key, next_id);
        if (inserted) ++next_id;
        ids(y, x) = it->second;
      }
  }

  // Cars, trees, rooftop structures: one mask each; buildings gathered for cutting.
  PixelGroups buildings;
  std::map<std::pair<int, std::uint32_t>, int> object_ids;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::uint8_t c = truth.classes(y, x);
      const auto part = static_cast<std::uint32_t>(truth.parts(y, x));
      std::pair<int, std::uint32_t> key;
      if (c == synth_class::kCar) key = {1, part};
      else if (c == synth_class::kTree) key = {2, part};
      else if (c == synth_class::kBuilding && part != 0) key = {3, (static_cast<std::uint32_t>(truth.buildings(y, x)) << 8) | part};
      else if (c == synth_class::kBuilding) {
        buildings[truth.buildings(y, x)].push_back(y * width + x);
        continue;
      } else {
        continue;
      }
      auto [it, inserted] = object_ids.try_emplace(key, next_id);
      if (inserted) ++next_id;
      ids(y, x) = it->second;
    }

  // Touching buildings (4-neighbour contact in this view) and the pairs that share a mask.
  std::map<std::uint32_t, std::set<std::uint32_t>> touching;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::uint16_t a = truth.buildings(y, x);
      if (!a) continue;
      for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}}) {
        if (x + dx >= width || y + dy >= height) continue;
        const std::uint16_t b = truth.buildings(y + dy, x + dx);
        if (b && b != a) touching[a].insert(b), touching[b].insert(a);
      }
    }
  const std::map<std::uint16_t, double> fractions = visibleRoofFractions(truth);
  std::map<std::uint32_t, std::uint32_t> merged_with;
  for (const auto& [id, pixels] : buildings) {
    if (merged_with.count(id)) continue;
    KeyedRandom rng(hashKey({view_key, kMergeDraw, id}));
    if (!rng.bernoulli(model.sam_merge_probability)) continue;
    for (std::uint32_t other : touching[id])
      if (!merged_with.count(other) && buildings.count(other)) {
        merged_with[id] = other, merged_with[other] = id;
        break;
      }
  }
  std::map<std::uint32_t, int> merged_ids;
  for (const auto& [id, pixels] : buildings) {
    const auto partner = merged_with.find(id);
    if (partner != merged_with.end()) {
      const std::uint32_t first = std::min(id, partner->second);
      auto [it, inserted] = merged_ids.try_emplace(first, next_id);
      if (inserted) ++next_id;
      for (int p : pixels) ids(p / width, p % width) = it->second;
      continue;
    }
    // Random straight cuts near the centroid of the largest piece, until the piece count is reached.
    const auto found = fractions.find(static_cast<std::uint16_t>(id));
    const int wanted = model.samPieces(found == fractions.end() ? 0.0 : found->second);
    KeyedRandom rng(hashKey({view_key, kPieceDraw, id}));
    std::vector<std::vector<int>> pieces{pixels};
    if (model.sam_facet_cut_probability > 0 &&
        KeyedRandom(hashKey({view_key, kFacetDraw, id})).bernoulli(model.sam_facet_cut_probability))
      pieces = facetPieces(pixels, truth);
    for (int attempt = 0; static_cast<int>(pieces.size()) < wanted && attempt < 20 * wanted; ++attempt) {
      const auto largest = std::max_element(pieces.begin(), pieces.end(),
                                            [](const auto& a, const auto& b) { return a.size() < b.size(); });
      if (largest->size() < 8) break;
      Eigen::Vector2d mean = Eigen::Vector2d::Zero(), low(1e9, 1e9), high(-1e9, -1e9);
      for (int p : *largest) {
        const Eigen::Vector2d q(p % width, p / width);
        mean += q, low = low.cwiseMin(q), high = high.cwiseMax(q);
      }
      mean /= static_cast<double>(largest->size());
      const Eigen::Vector2d extent = high - low;
      const Eigen::Vector2d through = mean + Eigen::Vector2d(rng.uniform(-0.2, 0.2) * extent.x(), rng.uniform(-0.2, 0.2) * extent.y());
      const double angle = rng.uniform(0, M_PI);
      const Eigen::Vector2d normal(std::cos(angle), std::sin(angle));
      std::vector<int> left, right;
      for (int p : *largest) ((Eigen::Vector2d(p % width, p / width) - through).dot(normal) < 0 ? left : right).push_back(p);
      const std::size_t smallest = std::max<std::size_t>(2, largest->size() / 8);
      if (left.size() < smallest || right.size() < smallest) continue;
      *largest = std::move(left);
      pieces.push_back(std::move(right));
    }
    for (const auto& piece : pieces) {
      for (int p : piece) ids(p / width, p % width) = next_id;
      ++next_id;
    }
    if (model.sam_missing_probability > 0) {
      KeyedRandom missing(hashKey({view_key, kMissingDraw, id}));
      if (missing.bernoulli(model.sam_missing_probability)) {
        const double fraction = missing.uniform(model.sam_missing_min, model.sam_missing_max);
        const auto target = static_cast<std::size_t>(std::lround(fraction * pixels.size()));
        for (int p : growPatches(pixels, width, height, target, 1, missing.next())) ids(p / width, p % width) = 0;
      }
    }
  }

  // Ids local to the view: a random permutation, then 1-px border jitter.
  const int count = next_id - 1;
  std::vector<int> permutation(static_cast<std::size_t>(count));
  std::iota(permutation.begin(), permutation.end(), 1);
  KeyedRandom shuffle(hashKey({view_key, kIdShuffle}));
  for (int k = count - 1; k > 0; --k) std::swap(permutation[k], permutation[shuffle.uniformInt(0, k)]);
  cv::Mat1w masks(height, width);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int id = ids(y, x);
      masks(y, x) = id == 0 || permutation[id - 1] > 65535 ? 0 : static_cast<std::uint16_t>(permutation[id - 1]);
    }
  return jitterBorders(masks, model.border_jitter_px, hashKey({view_key, kJitterX, 7}));
}

}  // namespace aerial_lift
