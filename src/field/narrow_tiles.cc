#include "narrow_tiles.h"

#ifdef AERIAL_LIFT_NARROW_TILES

#include <immintrin.h>

#include <algorithm>
#include <type_traits>

namespace aerial_lift {
namespace {

// The vector registers the tiles below are written in: 16 floats of AVX-512 where the build has it
// (twice the lanes and registers, so tiles of 64 rows by 6 columns), else 8 floats of AVX2 (tiles of
// 24 rows by 4 columns). A tile's accumulators, one column of A and a broadcast must fit in the
// registers (32 and 16). A last panel of fewer rows than the lanes (8 of 16) is read and written
// through a lane mask, so that nothing past the matrix is touched. Every output is the same sum in
// the same order (k ascending, one FMA each) in both, so both give the same bits.
#ifdef __AVX512F__
struct Lanes {
  using Vector = __m512;
  using Mask = __mmask16;
  static constexpr int kWidth = 16, kPanels = 4, kColumns = 6;
  static Mask first(int rows) { return static_cast<Mask>((1u << rows) - 1u); }
  template <bool kMasked>
  static Vector load(const float* p, Mask m) {
    if constexpr (kMasked) return _mm512_maskz_loadu_ps(m, p);
    return _mm512_loadu_ps(p);
  }
  template <bool kMasked>
  static void store(float* p, Mask m, Vector v) {
    if constexpr (kMasked) _mm512_mask_storeu_ps(p, m, v);
    else _mm512_storeu_ps(p, v);
  }
  static Vector zero() { return _mm512_setzero_ps(); }
  static Vector broadcast(const float* p) { return _mm512_set1_ps(*p); }
  static Vector fma(Vector a, Vector b, Vector c) { return _mm512_fmadd_ps(a, b, c); }
  // max(v, 0) as a masked move: GCC 12 warns about _mm512_max_ps's undefined pass-through operand.
  static Vector relu(Vector v) { return whereMaskPositive(v, v); }
  static Vector whereMaskPositive(Vector v, Vector mask) {
    return _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(mask, zero(), _CMP_GT_OQ), v);
  }
};
#else
struct Lanes {
  using Vector = __m256;
  using Mask = __m256i;
  static constexpr int kWidth = 8, kPanels = 3, kColumns = 4;
  static Mask first(int rows) {
    return _mm256_cmpgt_epi32(_mm256_set1_epi32(rows), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  }
  template <bool kMasked>
  static Vector load(const float* p, Mask m) {
    if constexpr (kMasked) return _mm256_maskload_ps(p, m);
    return _mm256_loadu_ps(p);
  }
  template <bool kMasked>
  static void store(float* p, Mask m, Vector v) {
    if constexpr (kMasked) _mm256_maskstore_ps(p, m, v);
    else _mm256_storeu_ps(p, v);
  }
  static Vector zero() { return _mm256_setzero_ps(); }
  static Vector broadcast(const float* p) { return _mm256_broadcast_ss(p); }
  static Vector fma(Vector a, Vector b, Vector c) { return _mm256_fmadd_ps(a, b, c); }
  static Vector relu(Vector v) { return _mm256_max_ps(v, zero()); }
  static Vector whereMaskPositive(Vector v, Vector mask) {
    return _mm256_and_ps(v, _mm256_cmp_ps(mask, zero(), _CMP_GT_OQ));
  }
};
#endif
constexpr int kWidth = Lanes::kWidth;
using Vector = Lanes::Vector;

// f(std::integral_constant<int, n>) for a run-time n in 1..N (nothing for 0): the column and panel
// remainders of the tiles as compile-time counts.
template <int N, typename F>
inline void withCount(int n, F&& f) {
  if constexpr (N > 0) {
    if (n == N) f(std::integral_constant<int, N>{});
    else withCount<N - 1>(n, f);
  }
}

// R panels of A (kWidth rows each; kMasked: one panel, of the lanes in `lanes`) times C columns of X.
template <int R, int C, bool kMasked>
inline void tile(const float* a, int rows, int depth, const float* x, float* y, NarrowOutput output,
                 const float* mask, Lanes::Mask lanes) {
  static_assert(!kMasked || R == 1, "a masked tile is one panel");
  // Every loop over R and C is unrolled, so that the accumulators stay in registers.
  Vector acc[R][C];
#pragma GCC unroll 6
  for (int r = 0; r < R; ++r)
#pragma GCC unroll 6
    for (int c = 0; c < C; ++c) acc[r][c] = Lanes::zero();
  for (int k = 0; k < depth; ++k) {
    const float* column = a + std::size_t(k) * rows;
    Vector w[R];
#pragma GCC unroll 6
    for (int r = 0; r < R; ++r) w[r] = Lanes::load<kMasked>(column + kWidth * r, lanes);
#pragma GCC unroll 6
    for (int c = 0; c < C; ++c) {
      const Vector b = Lanes::broadcast(x + std::size_t(c) * depth + k);
#pragma GCC unroll 6
      for (int r = 0; r < R; ++r) acc[r][c] = Lanes::fma(w[r], b, acc[r][c]);
    }
  }
#pragma GCC unroll 6
  for (int c = 0; c < C; ++c)
#pragma GCC unroll 6
    for (int r = 0; r < R; ++r) {
      Vector v = acc[r][c];
      if (output == NarrowOutput::kRelu) v = Lanes::relu(v);
      if (output == NarrowOutput::kMaskedByPositive)
        v = Lanes::whereMaskPositive(v, Lanes::load<kMasked>(mask + std::size_t(c) * rows + kWidth * r, lanes));
      Lanes::store<kMasked>(y + std::size_t(c) * rows + kWidth * r, lanes, v);
    }
}

// W's tile of R panels (kMasked: one panel, of the lanes in `lanes`) by C columns += the chunk's
// D X^T (`count` samples).
template <int R, int C, bool kMasked>
inline void outerProductTile(const float* d, int rows, const float* x, int depth, Eigen::Index count, float* w,
                             Lanes::Mask lanes) {
  static_assert(!kMasked || R == 1, "a masked tile is one panel");
  Vector acc[R][C];
#pragma GCC unroll 6
  for (int c = 0; c < C; ++c)
#pragma GCC unroll 6
    for (int r = 0; r < R; ++r) acc[r][c] = Lanes::load<kMasked>(w + std::size_t(c) * rows + kWidth * r, lanes);
  for (Eigen::Index s = 0; s < count; ++s) {
    const float* d_column = d + std::size_t(s) * rows;
    const float* x_column = x + std::size_t(s) * depth;
    Vector g[R];
#pragma GCC unroll 6
    for (int r = 0; r < R; ++r) g[r] = Lanes::load<kMasked>(d_column + kWidth * r, lanes);
#pragma GCC unroll 6
    for (int c = 0; c < C; ++c) {
      const Vector b = Lanes::broadcast(x_column + c);
#pragma GCC unroll 6
      for (int r = 0; r < R; ++r) acc[r][c] = Lanes::fma(g[r], b, acc[r][c]);
    }
  }
#pragma GCC unroll 6
  for (int c = 0; c < C; ++c)
#pragma GCC unroll 6
    for (int r = 0; r < R; ++r) Lanes::store<kMasked>(w + std::size_t(c) * rows + kWidth * r, lanes, acc[r][c]);
}

// Every row of a matrix of `rows` rows in tiles: kPanels panels at a time, then the full panels
// left, then the last rows through a lane mask. tile(panels, masked, first row, lanes) is called with
// compile-time panels and masked.
template <typename Tile>
inline void forEachRowTile(int rows, Tile&& tile) {
  const Lanes::Mask all = Lanes::first(kWidth);
  int r = 0;
  for (; r + Lanes::kPanels * kWidth <= rows; r += Lanes::kPanels * kWidth)
    tile(std::integral_constant<int, Lanes::kPanels>{}, std::false_type{}, r, all);
  withCount<Lanes::kPanels - 1>((rows - r) / kWidth, [&](auto panels) {
    tile(panels, std::false_type{}, r, all);
    r += decltype(panels)::value * kWidth;
  });
  if (rows > r) tile(std::integral_constant<int, 1>{}, std::true_type{}, r, Lanes::first(rows - r));
}

// All rows of A times C columns of X.
template <int C>
inline void columns(const float* a, int rows, int depth, const float* x, float* y, NarrowOutput output,
                    const float* mask) {
  forEachRowTile(rows, [&](auto panels, auto masked, int r, Lanes::Mask lanes) {
    tile<decltype(panels)::value, C, decltype(masked)::value>(a + r, rows, depth, x, y + r, output,
                                                              mask ? mask + r : nullptr, lanes);
  });
}

// Every row of W for C of its columns.
template <int C>
inline void outerProductColumns(const float* d, int rows, const float* x, int depth, Eigen::Index count, float* w) {
  forEachRowTile(rows, [&](auto panels, auto masked, int r, Lanes::Mask lanes) {
    outerProductTile<decltype(panels)::value, C, decltype(masked)::value>(d + r, rows, x, depth, count, w + r, lanes);
  });
}
}  // namespace

void tiledProduct(const float* a, int rows, int depth, const float* x, Eigen::Index count, float* y,
                  NarrowOutput output, const float* mask) {
  Eigen::Index j = 0;
  auto at = [&](const float* base, int leading) { return base ? base + std::size_t(j) * leading : nullptr; };
  auto some = [&](auto c) {
    columns<decltype(c)::value>(a, rows, depth, x + std::size_t(j) * depth, y + std::size_t(j) * rows, output,
                                at(mask, rows));
  };
  for (; j + Lanes::kColumns <= count; j += Lanes::kColumns) some(std::integral_constant<int, Lanes::kColumns>{});
  withCount<Lanes::kColumns - 1>(static_cast<int>(count - j), some);
}

void tiledOuterProducts(const float* d, int rows, const float* x, int depth, Eigen::Index count, float* w) {
  // A chunk's D and X (rows + depth floats per sample) stay in L1 while all of W's tiles use them.
  const Eigen::Index chunk = std::max<Eigen::Index>(16, 4096 / (rows + depth));
  for (Eigen::Index s = 0; s < count; s += chunk) {
    const Eigen::Index n = std::min(chunk, count - s);
    const float* d_chunk = d + std::size_t(s) * rows;
    const float* x_chunk = x + std::size_t(s) * depth;
    int c = 0;
    auto some = [&](auto columns) {
      outerProductColumns<decltype(columns)::value>(d_chunk, rows, x_chunk + c, depth, n, w + std::size_t(c) * rows);
    };
    for (; c + Lanes::kColumns <= depth; c += Lanes::kColumns) some(std::integral_constant<int, Lanes::kColumns>{});
    withCount<Lanes::kColumns - 1>(depth - c, some);
  }
}

}  // namespace aerial_lift

#endif
