#include "aerial_lift/fusion/small_object_vote.h"

#include <algorithm>
#include <cstddef>

#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace {

// Labels given to 3-D points, counted per class (unlabelled not counted).
class Tally {
 public:
  explicit Tally(int classes) : votes_(static_cast<std::size_t>(classes), 0) {}

  void add(int label) {
    if (label > 0 && label < static_cast<int>(votes_.size())) ++votes_[static_cast<std::size_t>(label)], ++total_;
  }
  // The label of `point` in every voter that sees it.
  void addVoters(const Eigen::Vector3d& point, const std::vector<VotingView>& voters) {
    Projection seen;
    for (const VotingView& voter : voters)
      if (projectVisible(voter.depth, point, seen)) add((*voter.labels)(seen.row, seen.column));
  }
  int total() const { return total_; }
  double share(int label) const { return total_ == 0 ? 0.0 : double(votes_[static_cast<std::size_t>(label)]) / total_; }
  // The most voted class that is none of `excluded`; `fallback` when none has a vote.
  int mostVotedExcept(const std::vector<int>& excluded, int fallback) const {
    int best = fallback, best_votes = 0;
    for (int c = 1; c < static_cast<int>(votes_.size()); ++c)
      if (votes_[static_cast<std::size_t>(c)] > best_votes && std::find(excluded.begin(), excluded.end(), c) == excluded.end())
        best = c, best_votes = votes_[static_cast<std::size_t>(c)];
    return best;
  }

 private:
  std::vector<int> votes_;
  int total_ = 0;
};

}  // namespace

cv::Mat1b voteSmallObjects(const cv::Mat1b& labels, const SamMaskSet& masks, const DepthView& view,
                           const std::vector<VotingView>& voters, const ClassTable& classes,
                           const SmallObjectVoteOptions& options) {
  cv::Mat1b voted = labels.clone();
  std::vector<int> objects;
  std::vector<double> min_share, max_area_m2;
  auto object = [&](int cls, double share, double area_m2) {
    if (cls >= 0) objects.push_back(cls), min_share.push_back(share), max_area_m2.push_back(area_m2);
  };
  object(classes.car(), options.car_share, options.max_car_area_m2);
  object(classes.tree(), options.tree_share, options.max_tree_area_m2);
  if (objects.empty()) return voted;

  // Each mask's votes (every stride-th pixel) and its ground area (z^2 / (fx fy) per pixel).
  const cv::Mat1w ids = masks.toIdMap();
  const cv::Mat1f& depth = view.depth;
  const double pixel_area = 1.0 / (view.view->camera->fx() * view.view->camera->fy());
  std::vector<Tally> mask_votes(masks.masks.size() + 1, Tally(classes.count()));
  std::vector<double> area_m2(masks.masks.size() + 1, 0.0);
  for (int r = 0; r < depth.rows; ++r)
    for (int c = 0; c < depth.cols; ++c) {
      const int id = ids(r, c);
      const float z = depth(r, c);
      if (id == 0 || z <= 0) continue;
      area_m2[static_cast<std::size_t>(id)] += double(z) * z * pixel_area;
      if (r % options.stride || c % options.stride) continue;
      mask_votes[static_cast<std::size_t>(id)].addVoters(backProject(view, r * depth.cols + c), voters);
    }
  // A mask becomes the first object class (car before tree) its size allows and its votes confirm.
  std::vector<int> mask_class(mask_votes.size(), -1);
  for (std::size_t id = 1; id < mask_votes.size(); ++id)
    for (std::size_t k = 0; k < objects.size() && mask_class[id] < 0; ++k)
      if (area_m2[id] <= max_area_m2[k] && mask_votes[id].share(objects[k]) >= min_share[k])
        mask_class[id] = objects[k];

  for (int r = 0; r < depth.rows; ++r)
    for (int c = 0; c < depth.cols; ++c) {
      const int id = ids(r, c);
      if (id != 0 && mask_class[static_cast<std::size_t>(id)] >= 0) {
        voted(r, c) = static_cast<uchar>(mask_class[static_cast<std::size_t>(id)]);
        continue;
      }
      const int label = labels(r, c);
      const auto object_index = std::find(objects.begin(), objects.end(), label) - objects.begin();
      if (depth(r, c) <= 0 || object_index == static_cast<std::ptrdiff_t>(objects.size())) continue;
      // A car or tree pixel in no confirmed mask: kept unless the views that see it say otherwise.
      Tally tally(classes.count());
      tally.addVoters(backProject(view, r * depth.cols + c), voters);
      if (tally.total() > 0 && tally.share(label) < min_share[static_cast<std::size_t>(object_index)])
        voted(r, c) = static_cast<uchar>(tally.mostVotedExcept(objects, classes.ground()));
    }
  return voted;
}

}  // namespace aerial_lift
