#include "aerial_lift/scene/scene.h"

#include <algorithm>
#include <unordered_set>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "aerial_lift/scene/camera_set.h"
#include "aerial_lift/pointcloud/las_reader.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/scene/colmap_model_io.h"
#include "aerial_lift/scene/depth_map.h"

namespace aerial_lift {
namespace fs = std::filesystem;
namespace {

std::string sizeText(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

void requireSize(const fs::path& path, cv::Size found, const View& view, const char* what) {
  const cv::Size expected(view.width(), view.height());
  if (found != expected)
    throw fileError(path, std::string(what) + " is " + sizeText(found) + " but camera " +
                              std::to_string(view.camera->id) + " of image " + view.name + " is " +
                              sizeText(expected));
}

fs::path firstExisting(std::initializer_list<fs::path> candidates) {
  for (const auto& c : candidates)
    if (fs::exists(c)) return c;
  return {};
}

int countFiles(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return 0;
  int count = 0;
  for (const auto& entry : fs::recursive_directory_iterator(folder, ec))
    if (entry.is_regular_file() && entry.path().filename().string().front() != '.') ++count;
  return count;
}

// Positions and normals of a model-frame cloud mapped into ENU metres.
class EnuPointSource : public PointSource {
 public:
  EnuPointSource(std::unique_ptr<PointSource> source, Similarity3 model_to_enu)
      : source_(std::move(source)), transform_(std::move(model_to_enu)) {}
  std::uint64_t count() const override { return source_->count(); }
  bool hasNormals() const override { return source_->hasNormals(); }
  bool hasColors() const override { return source_->hasColors(); }
  bool read(std::size_t max_points, PointChunk& chunk) override {
    if (!source_->read(max_points, chunk)) return false;
    for (auto& p : chunk.positions) p = transform_.apply(p);
    const Eigen::Matrix3f rotation = transform_.rotation.cast<float>();
    for (auto& n : chunk.normals) n = rotation * n;
    return true;
  }

 private:
  std::unique_ptr<PointSource> source_;
  Similarity3 transform_;
};

std::unique_ptr<PointSource> openModelFrameCloud(const fs::path& path) {
  if (path.extension() == ".ply") return std::make_unique<PlyReader>(path);
  if (path.extension() == ".las" || path.extension() == ".laz")
    return std::make_unique<LasReader>(path);
  throw fileError(path, "unsupported point cloud format (expected .ply, .las or .laz)");
}

}  // namespace

Scene Scene::open(const fs::path& root, const SceneOpenOptions& options) {
  requireDirectory(root);
  Scene scene;
  scene.root_ = root;
  scene.model_ = std::make_shared<SparseModel>(readSparseModel(root / "sparse"));
  scene.georeference_ = Georeference::fromJsonFile(root / "geo.json");
  if (fs::exists(root / "classes.json")) scene.classes_ = ClassTable::fromJsonFile(root / "classes.json");
  else scene.classes_ = ClassTable::defaults();

  std::vector<const Image*> images;
  for (const auto& [id, image] : scene.model_->images) images.push_back(&image);
  std::sort(images.begin(), images.end(), [](const Image* a, const Image* b) { return a->name < b->name; });
  std::vector<std::string> names;
  for (const Image* image : images) names.push_back(image->name);
  scene.split_ = fs::exists(root / "split.json") ? Split::fromJsonFile(root / "split.json", names)
                                                 : Split::everyEighth(names);

  const Similarity3& similarity = scene.georeference_->modelToEnuTransform();
  for (const Image* image : images) {
    View view;
    view.index = scene.views_.size();
    view.image_id = image->id;
    view.name = image->name;
    view.stem = fs::path(image->name).replace_extension("").string();
    view.camera = &scene.model_->cameras.at(image->camera_id);
    view.test = scene.split_.isTest(image->name);
    setViewPose(view, image->rotationMatrix(), image->translation, similarity);
    scene.views_.push_back(view);
  }
  scene.findViewFiles(options);
  return scene;
}

void Scene::findViewFiles(const SceneOpenOptions& options) {
  inventory_.image_files = countFiles(root_ / "images");
  int without_depth = 0;
  for (View& view : views_) {
    view.image_path = root_ / "images" / view.name;
    if (!fs::exists(view.image_path))
      throw fileError(view.image_path, "not found (image " + std::to_string(view.image_id) +
                                           " of the COLMAP model)");
    view.depth_path = firstExisting({root_ / "depth" / (view.name + ".geometric.bin"),
                                     root_ / "depth" / (view.name + ".photometric.bin")});
    view.semantic_path = firstExisting({root_ / "labels" / "semantic" / (view.stem + ".png")});
    view.sam_path = firstExisting({root_ / "labels" / "sam" / (view.stem + ".png"),
                                   root_ / "labels" / "sam" / (view.stem + ".json")});
    inventory_.depth_maps += !view.depth_path.empty();
    without_depth += view.depth_path.empty();
    inventory_.semantic_labels += !view.semantic_path.empty();
    if (!view.sam_path.empty()) (view.sam_path.extension() == ".json" ? inventory_.sam_json : inventory_.sam_png)++;
    if (!options.check_view_files) continue;
    requireSize(view.image_path, probeImageSize(view.image_path), view, "image");
    if (!view.depth_path.empty()) {
      const auto header = readColmapArrayHeader(view.depth_path);
      if (header.channels != 1) throw fileError(view.depth_path, "a depth map must have 1 channel");
      requireSize(view.depth_path, {header.width, header.height}, view, "depth map");
    }
    if (!view.semantic_path.empty())
      requireSize(view.semantic_path, probeImageSize(view.semantic_path), view, "semantic label map");
    if (!view.sam_path.empty()) {
      const cv::Size size = view.sam_path.extension() == ".json" ? readSamMaskJson(view.sam_path).size
                                                                 : probeImageSize(view.sam_path);
      if (size.area() > 0) requireSize(view.sam_path, size, view, "SAM mask");
    }
  }
  if (without_depth > 0 && inventory_.depth_maps > 0)
    inventory_.notes.push_back(std::to_string(without_depth) + " of " + std::to_string(views_.size()) +
                               " views have no MVS depth map");
  inventory_.dense_path = firstExisting({root_ / "dense.ply", root_ / "dense.las", root_ / "dense.laz"});
  if (!inventory_.dense_path.empty()) inventory_.dense_points = openModelFrameCloud(inventory_.dense_path)->count();
}

std::vector<const View*> Scene::trainViews() const {
  std::vector<const View*> result;
  for (const View& v : views_)
    if (!v.test) result.push_back(&v);
  return result;
}

std::vector<const View*> Scene::testViews() const {
  std::vector<const View*> result;
  for (const View& v : views_)
    if (v.test) result.push_back(&v);
  return result;
}

const View* Scene::findView(const std::string& name) const {
  for (const View& v : views_)
    if (v.name == name) return &v;
  return nullptr;
}

Scene Scene::withViews(const std::vector<std::string>& names) const {
  std::unordered_set<std::string> wanted(names.begin(), names.end());
  Scene subset = *this;
  subset.views_.clear();
  for (const View& v : views_) {
    if (wanted.erase(v.name) == 0) continue;
    subset.views_.push_back(v);
    subset.views_.back().index = subset.views_.size() - 1;
  }
  if (!wanted.empty()) throw fileError(root_ / "sparse", "has no image named " + *wanted.begin());
  return subset;
}

double Scene::metresPerModelUnit() const { return georeference_->modelToEnuTransform().scale; }

std::unique_ptr<PointSource> Scene::openDensePoints() const {
  if (inventory_.dense_path.empty())
    throw fileError(root_, "the scene has no dense point cloud (dense.ply, dense.las or dense.laz)");
  return openPointFile(inventory_.dense_path);
}

std::unique_ptr<PointSource> Scene::openPointFile(const fs::path& path) const {
  return std::make_unique<EnuPointSource>(openModelFrameCloud(path), georeference_->modelToEnuTransform());
}

cv::Mat3b Scene::loadImage(const View& view) const {
  cv::Mat3b image = readRgbImage(view.image_path);
  requireSize(view.image_path, image.size(), view, "image");
  return image;
}

cv::Mat1f Scene::loadDepth(const View& view) const {
  if (view.depth_path.empty()) return {};
  cv::Mat1f depth = readColmapDepthMap(view.depth_path);
  requireSize(view.depth_path, depth.size(), view, "depth map");
  const float scale = static_cast<float>(metresPerModelUnit());
  if (scale != 1.0f) depth *= scale;
  return depth;
}

cv::Mat1b Scene::loadSemantic(const View& view) const {
  if (view.semantic_path.empty()) return {};
  cv::Mat1b labels = readSingleChannelImage(view.semantic_path, CV_8U);
  requireSize(view.semantic_path, labels.size(), view, "semantic label map");
  return labels;
}

SamMaskSet Scene::loadSamMasks(const View& view) const {
  const cv::Size size(view.width(), view.height());
  if (view.sam_path.empty()) return SamMaskSet{size, {}};
  SamMaskSet masks = readSamMasks(view.sam_path);
  if (masks.size.area() == 0) masks.size = size;
  requireSize(view.sam_path, masks.size, view, "SAM mask");
  return masks;
}

}  // namespace aerial_lift
