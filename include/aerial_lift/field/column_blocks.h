#pragma once
// A batch's samples are the columns of its matrices; these helpers run the work over them in
// blocks on every thread (TBB), so that no pass over a batch leaves the other cores idle.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace aerial_lift {

// Columns per block where a pass has no reason to choose: large enough to amortise the task,
// small enough to keep a block's columns in L2.
constexpr Eigen::Index kColumnBlock = 4096;

// body(begin, count) over [0, columns), in blocks of at most `block` columns, on all threads.
template <typename Body>
void forEachColumnBlock(Eigen::Index columns, Eigen::Index block, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, columns, block), [&](const auto& range) {
    for (Eigen::Index begin = range.begin(); begin < range.end(); begin += block)
      body(begin, std::min(block, range.end() - begin));
  });
}

// to = from (same shape, e.g. between storage orders).
template <typename To, typename From>
void copyColumns(To& to, const From& from) {
  forEachColumnBlock(from.cols(), kColumnBlock, [&](Eigen::Index begin, Eigen::Index count) {
    to.middleCols(begin, count) = from.middleCols(begin, count);
  });
}

// to's column k = from's column columns[k].
inline void gatherColumns(const Eigen::MatrixXf& from, const std::vector<std::uint32_t>& columns,
                          Eigen::MatrixXf& to) {
  to.resize(from.rows(), static_cast<Eigen::Index>(columns.size()));
  forEachColumnBlock(to.cols(), kColumnBlock, [&](Eigen::Index begin, Eigen::Index count) {
    for (Eigen::Index k = begin; k < begin + count; ++k) to.col(k) = from.col(columns[static_cast<std::size_t>(k)]);
  });
}

}  // namespace aerial_lift
