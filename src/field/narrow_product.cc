#include "aerial_lift/field/narrow_product.h"

#include <algorithm>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

namespace aerial_lift {
namespace {

void eigenProduct(const float* a, int rows, int depth, const float* x, Eigen::Index count, float* y,
                  NarrowOutput output, const float* mask) {
  Eigen::Map<Eigen::MatrixXf> out(y, rows, count);
  out.noalias() = Eigen::Map<const Eigen::MatrixXf>(a, rows, depth) * Eigen::Map<const Eigen::MatrixXf>(x, depth, count);
  if (output == NarrowOutput::kRelu) out = out.cwiseMax(0.0f);
  if (output == NarrowOutput::kMaskedByPositive)
    out = (Eigen::Map<const Eigen::MatrixXf>(mask, rows, count).array() > 0.0f).select(out, 0.0f);
}

#if defined(__AVX2__) && defined(__FMA__)
// R row vectors (8 rows each) of A times C columns of X.
template <int R, int C>
inline void tile(const float* a, int rows, int depth, const float* x, float* y, NarrowOutput output,
                 const float* mask) {
  // Every loop over R and C is unrolled, so that the accumulators stay in registers.
  __m256 acc[R][C];
#pragma GCC unroll 4
  for (int r = 0; r < R; ++r)
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) acc[r][c] = _mm256_setzero_ps();
  for (int k = 0; k < depth; ++k) {
    const float* column = a + std::size_t(k) * rows;
    __m256 b[C];
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) b[c] = _mm256_broadcast_ss(x + std::size_t(c) * depth + k);
#pragma GCC unroll 4
    for (int r = 0; r < R; ++r) {
      const __m256 w = _mm256_loadu_ps(column + 8 * r);
#pragma GCC unroll 4
      for (int c = 0; c < C; ++c) acc[r][c] = _mm256_fmadd_ps(w, b[c], acc[r][c]);
    }
  }
  const __m256 zero = _mm256_setzero_ps();
#pragma GCC unroll 4
  for (int c = 0; c < C; ++c)
#pragma GCC unroll 4
    for (int r = 0; r < R; ++r) {
      __m256 v = acc[r][c];
      if (output == NarrowOutput::kRelu) v = _mm256_max_ps(v, zero);
      if (output == NarrowOutput::kMaskedByPositive)
        v = _mm256_and_ps(v, _mm256_cmp_ps(_mm256_loadu_ps(mask + std::size_t(c) * rows + 8 * r), zero, _CMP_GT_OQ));
      _mm256_storeu_ps(y + std::size_t(c) * rows + 8 * r, v);
    }
}

// W's tile of R 8-row panels by C columns += the chunk's D X^T (`count` samples).
template <int R, int C>
inline void outerProductTile(const float* d, int rows, const float* x, int depth, Eigen::Index count, float* w) {
  __m256 acc[R][C];
#pragma GCC unroll 4
  for (int c = 0; c < C; ++c)
#pragma GCC unroll 4
    for (int r = 0; r < R; ++r) acc[r][c] = _mm256_loadu_ps(w + std::size_t(c) * rows + 8 * r);
  for (Eigen::Index s = 0; s < count; ++s) {
    const float* d_column = d + std::size_t(s) * rows;
    const float* x_column = x + std::size_t(s) * depth;
    __m256 g[R];
#pragma GCC unroll 4
    for (int r = 0; r < R; ++r) g[r] = _mm256_loadu_ps(d_column + 8 * r);
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) {
      const __m256 b = _mm256_broadcast_ss(x_column + c);
#pragma GCC unroll 4
      for (int r = 0; r < R; ++r) acc[r][c] = _mm256_fmadd_ps(g[r], b, acc[r][c]);
    }
  }
#pragma GCC unroll 4
  for (int c = 0; c < C; ++c)
#pragma GCC unroll 4
    for (int r = 0; r < R; ++r) _mm256_storeu_ps(w + std::size_t(c) * rows + 8 * r, acc[r][c]);
}

// Every row panel of W (24, 16 or 8 rows) for C columns.
template <int C>
inline void outerProductColumns(const float* d, int rows, const float* x, int depth, Eigen::Index count, float* w) {
  int r = 0;
  for (; r + 24 <= rows; r += 24) outerProductTile<3, C>(d + r, rows, x, depth, count, w + r);
  if (rows - r == 16) outerProductTile<2, C>(d + r, rows, x, depth, count, w + r);
  if (rows - r == 8) outerProductTile<1, C>(d + r, rows, x, depth, count, w + r);
}

// All rows of A (in panels of 24, 16 or 8) times C columns of X.
template <int C>
inline void columns(const float* a, int rows, int depth, const float* x, float* y, NarrowOutput output,
                    const float* mask) {
  int r = 0;
  for (; r + 24 <= rows; r += 24) tile<3, C>(a + r, rows, depth, x, y + r, output, mask ? mask + r : nullptr);
  if (rows - r == 16) tile<2, C>(a + r, rows, depth, x, y + r, output, mask ? mask + r : nullptr);
  if (rows - r == 8) tile<1, C>(a + r, rows, depth, x, y + r, output, mask ? mask + r : nullptr);
}
#endif

}  // namespace

void narrowProduct(const float* a, int rows, int depth, const float* x, Eigen::Index count, float* y,
                   NarrowOutput output, const float* mask) {
#if defined(__AVX2__) && defined(__FMA__)
  if (rows % 8 == 0) {
    Eigen::Index j = 0;
    auto at = [&](const float* base, int leading) { return base ? base + std::size_t(j) * leading : nullptr; };
    for (; j + 4 <= count; j += 4) columns<4>(a, rows, depth, x + std::size_t(j) * depth, y + std::size_t(j) * rows, output, at(mask, rows));
    switch (count - j) {
      case 3: columns<3>(a, rows, depth, x + std::size_t(j) * depth, y + std::size_t(j) * rows, output, at(mask, rows)); break;
      case 2: columns<2>(a, rows, depth, x + std::size_t(j) * depth, y + std::size_t(j) * rows, output, at(mask, rows)); break;
      case 1: columns<1>(a, rows, depth, x + std::size_t(j) * depth, y + std::size_t(j) * rows, output, at(mask, rows)); break;
      default: break;
    }
    return;
  }
#endif
  eigenProduct(a, rows, depth, x, count, y, output, mask);
}

void accumulateOuterProducts(const float* d, int rows, const float* x, int depth, Eigen::Index count, float* w) {
#if defined(__AVX2__) && defined(__FMA__)
  if (rows % 8 == 0) {
    // A chunk's D and X (rows + depth floats per sample) stay in L1 while all of W's tiles use them.
    const Eigen::Index chunk = std::max<Eigen::Index>(16, 4096 / (rows + depth));
    for (Eigen::Index s = 0; s < count; s += chunk) {
      const Eigen::Index n = std::min(chunk, count - s);
      const float* d_chunk = d + std::size_t(s) * rows;
      const float* x_chunk = x + std::size_t(s) * depth;
      int c = 0;
      for (; c + 4 <= depth; c += 4) outerProductColumns<4>(d_chunk, rows, x_chunk + c, depth, n, w + std::size_t(c) * rows);
      switch (depth - c) {
        case 3: outerProductColumns<3>(d_chunk, rows, x_chunk + c, depth, n, w + std::size_t(c) * rows); break;
        case 2: outerProductColumns<2>(d_chunk, rows, x_chunk + c, depth, n, w + std::size_t(c) * rows); break;
        case 1: outerProductColumns<1>(d_chunk, rows, x_chunk + c, depth, n, w + std::size_t(c) * rows); break;
        default: break;
      }
    }
    return;
  }
#endif
  Eigen::Map<Eigen::MatrixXf>(w, rows, depth).noalias() +=
      Eigen::Map<const Eigen::MatrixXf>(d, rows, count) * Eigen::Map<const Eigen::MatrixXf>(x, depth, count).transpose();
}

}  // namespace aerial_lift
