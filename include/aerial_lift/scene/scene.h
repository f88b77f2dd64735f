#pragma once
// The Scene every stage works on: a scene folder (DESIGN.md §2) opened and validated — the COLMAP
// model, the georeference, classes and split, and for each registered image the paths of its image,
// MVS depth, semantic labels and SAM masks. Pixels are loaded per view on demand, so a scene of a
// thousand images never holds them all in memory. Geometry is exposed in the local ENU frame in
// metres (the model frame mapped through geo.json's similarity), as the fields work in it.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "aerial_lift/geo/georeference.h"
#include "aerial_lift/pointcloud/point_source.h"
#include "aerial_lift/scene/class_table.h"
#include "aerial_lift/scene/sam_masks.h"
#include "aerial_lift/scene/sparse_model.h"
#include "aerial_lift/scene/split.h"

namespace aerial_lift {

// A registered image with its camera, its pose in ENU metres and its per-view files.
struct View {
  std::size_t index = 0;        // position in Scene::views()
  std::uint32_t image_id = 0;
  std::string name;             // as in the model, e.g. "DJI_0042.JPG" or "cam1/0042.jpg"
  std::string stem;             // name without extension: label files are <stem>.png
  const Camera* camera = nullptr;
  bool test = false;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // ENU -> camera
  Eigen::Vector3d center = Eigen::Vector3d::Zero();        // projection centre in ENU
  std::filesystem::path image_path;
  std::filesystem::path depth_path;     // empty when the view has no MVS depth
  std::filesystem::path semantic_path;  // empty when absent
  std::filesystem::path sam_path;       // .png or .json; empty when absent

  int width() const { return camera->width; }
  int height() const { return camera->height; }
  Eigen::Vector3d toCamera(const Eigen::Vector3d& enu) const { return rotation * (enu - center); }
};

// What the folder holds, counted while validating (aerial_lift info prints it).
struct SceneInventory {
  int image_files = 0;      // files in images/
  int depth_maps = 0;
  int semantic_labels = 0;
  int sam_png = 0;
  int sam_json = 0;
  std::uint64_t dense_points = 0;
  std::filesystem::path dense_path;  // empty when the scene has no dense cloud
  std::vector<std::string> notes;    // non-fatal findings (e.g. "3 views have no depth map")
};

struct SceneOpenOptions {
  // Read every image, depth, label and SAM header and check its size against its camera.
  bool check_view_files = true;
};

class Scene {
 public:
  static Scene open(const std::filesystem::path& root, const SceneOpenOptions& options = {});

  const std::filesystem::path& root() const { return root_; }
  const SparseModel& model() const { return *model_; }
  const std::vector<View>& views() const { return views_; }
  std::vector<const View*> trainViews() const;
  std::vector<const View*> testViews() const;
  const View* findView(const std::string& name) const;
  // The same scene with only the named views (a block's photos: training and held-out ones keep
  // their split), renumbered in the scene's order; unknown names are an Error.
  Scene withViews(const std::vector<std::string>& names) const;
  const ClassTable& classes() const { return classes_; }
  const Split& split() const { return split_; }
  const Georeference& georeference() const { return *georeference_; }
  const SceneInventory& inventory() const { return inventory_; }
  // Metres per model unit (the scale of geo.json's similarity).
  double metresPerModelUnit() const;

  // The dense MVS cloud, positions and normals in ENU metres; Error when the scene has none.
  std::unique_ptr<PointSource> openDensePoints() const;
  // Any cloud in the model frame (.ply or .las), mapped to ENU metres the same way.
  std::unique_ptr<PointSource> openPointFile(const std::filesystem::path& path) const;
  bool hasDensePoints() const { return !inventory_.dense_path.empty(); }

  // Pixels of one view, checked against the view's camera size.
  cv::Mat3b loadImage(const View& view) const;
  // Camera-frame depth in metres, 0 where there is none; empty when the view has no depth map.
  cv::Mat1f loadDepth(const View& view) const;
  // Class ids; empty when the view has no semantic labels.
  cv::Mat1b loadSemantic(const View& view) const;
  // Empty set (of the view's size) when the view has no SAM masks.
  SamMaskSet loadSamMasks(const View& view) const;

 private:
  Scene() = default;
  void findViewFiles(const SceneOpenOptions& options);

  std::filesystem::path root_;
  std::shared_ptr<SparseModel> model_;
  std::vector<View> views_;
  ClassTable classes_;
  Split split_;
  std::optional<Georeference> georeference_;  // always set once open() returns
  SceneInventory inventory_;
};

}  // namespace aerial_lift
