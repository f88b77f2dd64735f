#include "aerial_lift/blocks/seam_join.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

namespace aerial_lift {
namespace {

// A block's building: (block, id) in one key.
using Piece = std::uint64_t;
Piece pieceOf(int block, std::uint32_t id) { return (std::uint64_t(block) << 32) | id; }

// Disjoint sets over pieces, merging towards the smaller key so that every set's root is its first piece.
class PieceSets {
 public:
  Piece find(Piece piece) {
    auto found = parent_.find(piece);
    if (found == parent_.end()) return parent_[piece] = piece;
    if (found->second == piece) return piece;
    const Piece root = find(found->second);
    parent_[piece] = root;
    return root;
  }
  void join(Piece a, Piece b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::unordered_map<Piece, Piece> parent_;
};

// The entry of `labels` for point `index`, or -1.
std::ptrdiff_t entryOf(const BlockLabels& labels, std::uint64_t index) {
  const auto found = std::lower_bound(labels.indices.begin(), labels.indices.end(), index);
  return found != labels.indices.end() && *found == index ? found - labels.indices.begin() : -1;
}

}  // namespace

JoinedLabels joinBlockLabels(const BlockPlan& plan, const std::vector<BlockLabels>& blocks,
                             const std::vector<Eigen::Vector3d>& positions, const SeamJoinOptions& options) {
  const std::size_t n = positions.size();
  JoinedLabels joined;
  joined.classes.assign(n, 0);
  joined.building_ids.assign(n, 0);
  joined.confidences.assign(n, 0);
  std::vector<Piece> pieces(n, 0);  // the point's (core block, local id); 0 = no building
  // votes[(piece of B, block A)][id in A]: B's building points in A's core, by what A says they are.
  std::map<std::pair<Piece, int>, std::map<std::uint32_t, std::size_t>> votes;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const BlockLabels& labels = blocks[b];
    for (std::size_t k = 0; k < labels.size(); ++k) {
      const std::uint64_t i = labels.indices[k];
      const int a = plan.coreBlockAt(positions[i].x(), positions[i].y());
      if (a == static_cast<int>(b)) {
        joined.classes[i] = labels.classes[k];
        joined.confidences[i] = labels.confidences[k];
        if (labels.building_ids[k] != 0) pieces[i] = pieceOf(a, labels.building_ids[k]);
      } else if (a >= 0 && labels.building_ids[k] != 0) {
        const std::ptrdiff_t there = entryOf(blocks[a], i);
        if (there >= 0 && blocks[a].classes[there] != 0)
          ++votes[{pieceOf(static_cast<int>(b), labels.building_ids[k]), a}][blocks[a].building_ids[there]];
      }
    }
  }
  // Each piece's match in every other block it reaches into; a pair that match each other is one building.
  std::map<std::pair<Piece, int>, Piece> matches;
  for (const auto& [key, by_id] : votes) {
    std::size_t total = 0, best = 0;
    std::uint32_t best_id = 0;
    for (const auto& [id, count] : by_id) {
      total += count;
      if (id != 0 && count > best) best = count, best_id = id;
    }
    if (best_id != 0 && best >= options.min_points && double(best) >= options.majority * double(total))
      matches[key] = pieceOf(key.second, best_id);
  }
  PieceSets sets;
  for (const auto& [key, other] : matches) {
    const auto back = matches.find({other, static_cast<int>(key.first >> 32)});
    if (key.first < other && back != matches.end() && back->second == key.first) {
      sets.join(key.first, other);
      ++joined.statistics.matches;
    }
  }
  // Buildings numbered in the order of their first piece.
  std::map<Piece, std::uint32_t> numbers;
  std::set<Piece> seen;
  for (Piece piece : pieces)
    if (piece != 0) seen.insert(piece);
  for (Piece piece : seen) numbers.emplace(sets.find(piece), 0);
  std::uint32_t next = 0;
  for (auto& entry : numbers) entry.second = ++next;
  for (std::size_t i = 0; i < n; ++i)
    if (pieces[i] != 0) joined.building_ids[i] = numbers.at(sets.find(pieces[i]));
  joined.statistics.pieces = seen.size();
  joined.statistics.buildings = numbers.size();
  return joined;
}

}  // namespace aerial_lift
