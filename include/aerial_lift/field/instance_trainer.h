#pragma once
// The instance stage: with the geometry frozen, trains a LabelField on building pixels' segment
// ids with either of the paper's two methods — Contrastive Lift (embeddings, slow-fast
// contrastive + concentration losses, slow head an EMA of the fast one) or Panoptic Lifting's
// linear assignment (K slots, Hungarian matching per view). Segment ids are local to a view (raw
// SAM masks) or consistent across views (grouped masks, ground truth); a batch takes a few views
// and many pixels of each.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <random>
#include <string>

#include "aerial_lift/field/contrastive_loss.h"
#include "aerial_lift/field/label_field_optimizer.h"
#include "aerial_lift/field/occupancy_grid.h"
#include "aerial_lift/field/radiance_field.h"
#include "aerial_lift/field/semantic_trainer.h"
#include "aerial_lift/field/training_pixels.h"

namespace aerial_lift {

enum class InstanceMethod { Contrastive, LinearAssignment };
std::string instanceMethodName(InstanceMethod method);
InstanceMethod instanceMethodFromName(const std::string& name);
// What an instance field's output is compared on, by its prototypes and by the query alike: the
// embedding itself (Contrastive Lift) or the softmax of the slot logits (linear assignment).
Eigen::VectorXf comparableInstanceOutput(InstanceMethod method, const float* output, int outputs);

struct InstanceTrainingConfig {
  InstanceMethod method = InstanceMethod::Contrastive;
  int iterations = 1500;
  int views_per_batch = 8;
  int pixels_per_view = 256;
  float learning_rate = 1e-2f;
  float final_learning_rate = 1e-3f;
  float slow_momentum = 0.9f;  // EMA of the slow head (Contrastive Lift)
  ContrastiveLossConfig contrastive;

  nlohmann::json toJson() const;
  static InstanceTrainingConfig fromJson(const nlohmann::json& json, const InstanceTrainingConfig& defaults);
};

// Segment ids per training view (0 = not supervised), and whether ids mean the same segment in
// every view.
struct InstanceLabels {
  std::vector<const View*> views;
  std::vector<cv::Mat1i> ids;
  bool consistent_across_views = false;
};

class InstanceTrainer {
 public:
  InstanceTrainer(const InstanceLabels& labels, const SceneBox& box, const RadianceField& geometry,
                  const OccupancyGrid& occupancy, const MarchingConfig& marching, LabelField& head,
                  LabelField* slow_head, const InstanceTrainingConfig& config, std::uint64_t seed);

  LabelStepStatistics step();
  int iteration() const { return iteration_; }
  void save(Checkpoint& checkpoint) const;
  void restore(const Checkpoint& checkpoint);

 private:
  struct LabelledPixel {
    std::uint32_t pixel;
    std::uint32_t segment;
  };

  SceneBox box_;
  const RadianceField& geometry_;
  const OccupancyGrid& occupancy_;
  MarchingConfig marching_;
  LabelField& head_;
  LabelField* slow_head_;
  InstanceTrainingConfig config_;
  LabelFieldOptimizer optimizer_;
  std::vector<const View*> views_;
  CameraRayCache ray_cache_;
  std::vector<const CameraRays*> view_rays_;
  std::vector<std::vector<LabelledPixel>> pixels_;  // per view
  std::vector<std::size_t> usable_views_;
  bool consistent_ = false;
  std::mt19937_64 random_;
  int iteration_ = 0;
};

}  // namespace aerial_lift
