#include "snapped_segments.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "polygon_distance.h"

namespace aerial_lift {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Where two segments cross (or nearly touch, within their parameter range widened by `slack`).
std::optional<Eigen::Vector2d> crossing(const Segment2d& s, const Segment2d& t, double slack) {
  const Eigen::Vector2d r = s.b - s.a, q = t.b - t.a;
  const double denominator = cross(r, q);
  if (std::abs(denominator) < 1e-12 * r.norm() * q.norm()) return std::nullopt;
  const double u = cross(t.a - s.a, q) / denominator;
  const double v = cross(t.a - s.a, r) / denominator;
  const double su = slack / r.norm(), sv = slack / q.norm();
  if (u < -su || u > 1 + su || v < -sv || v > 1 + sv) return std::nullopt;
  return s.a + u * r;
}

class PointSnapper {
 public:
  explicit PointSnapper(double epsilon) : epsilon_(epsilon) {}
  // The representative within epsilon, or the point itself as a new one.
  Eigen::Vector2d snap(const Eigen::Vector2d& p) {
    for (const Eigen::Vector2d& r : representatives_)
      if ((r - p).norm() <= epsilon_) return r;
    representatives_.push_back(p);
    return p;
  }
  const std::vector<Eigen::Vector2d>& representatives() const { return representatives_; }

 private:
  double epsilon_;
  std::vector<Eigen::Vector2d> representatives_;
};

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> snapSegments(const std::vector<Segment2d>& segments, std::size_t fixed,
                                                       double epsilon) {
  PointSnapper snapper(epsilon);
  for (std::size_t i = 0; i < std::min(fixed, segments.size()); ++i) snapper.snap(segments[i].a), snapper.snap(segments[i].b);
  for (std::size_t i = fixed; i < segments.size(); ++i) snapper.snap(segments[i].a), snapper.snap(segments[i].b);
  for (std::size_t i = fixed; i < segments.size(); ++i)
    for (std::size_t j = 0; j < segments.size(); ++j)
      if (j < fixed || j > i)
        if (const auto p = crossing(segments[i], segments[j], epsilon)) snapper.snap(*p);

  std::vector<std::vector<Eigen::Vector2d>> polylines;
  for (const Segment2d& s : segments) {
    const Eigen::Vector2d direction = s.b - s.a;
    std::vector<std::pair<double, Eigen::Vector2d>> along;
    for (const Eigen::Vector2d& r : snapper.representatives())
      if (distanceToSegment(r, s.a, s.b) <= epsilon) along.emplace_back((r - s.a).dot(direction), r);
    std::sort(along.begin(), along.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<Eigen::Vector2d> polyline;
    for (const auto& [t, r] : along)
      if (polyline.empty() || polyline.back() != r) polyline.push_back(r);
    if (polyline.size() >= 2) polylines.push_back(std::move(polyline));
  }
  return polylines;
}

}  // namespace aerial_lift
