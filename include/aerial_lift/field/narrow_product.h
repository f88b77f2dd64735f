#pragma once
// One layer of the field's small networks on a batch, and its weight gradient (below): Y = op(A X)
// for a narrow matrix A (M x K, at most a few dozen rows and columns, as the 64-wide layers) and a
// wide batch X (K x n, one column per sample), all column-major. It is the CPU analogue of
// tiny-cuda-nn's fully fused MLP layer: A stays in L1 cache, a few samples at a time are multiplied
// in vector registers without the packing a general matrix product does, and the activation (ReLU)
// or the ReLU's backward mask is applied before the result leaves the registers. Written by hand
// because no packaged BLAS fuses the activation and Eigen's general product packs X for every block
// (a tenth of a training step).
// The tiles (src/field/narrow_tiles.h) are AVX-512 where the building machine has it, else AVX2,
// with the same results to the bit. Rows not a multiple of 8 (the 3-colour and 5-class output
// layers) and builds without AVX2/FMA take Eigen's product, whose sums those layers were always
// trained with (tiles with a masked last panel might be faster there, but sum in another order).

#include <Eigen/Core>

namespace aerial_lift {

enum class NarrowOutput {
  kLinear,      // Y = A X
  kRelu,        // Y = max(A X, 0)
  kMaskedByPositive,  // Y = A X where mask > 0, else 0 (the ReLU's backward pass; mask is M x n)
};

// x: K x count (leading dimension K), y: M x count (leading dimension M), a: M x K.
void narrowProduct(const float* a, int rows, int depth, const float* x, Eigen::Index count, float* y,
                   NarrowOutput output, const float* mask = nullptr);

// The layer's weight gradient over a batch: W += D X^T for D (M x count, the output gradients) and X
// (K x count, the layer's inputs), W M x K, all column-major. The batch is taken in chunks small
// enough for L1, each chunk's D X^T added to W in tiles of row panels by a few columns held in
// registers: no packing of X, which Eigen's general product does for every block.
void accumulateOuterProducts(const float* d, int rows, const float* x, int depth, Eigen::Index count, float* w);

}  // namespace aerial_lift
