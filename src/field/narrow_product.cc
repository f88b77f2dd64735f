#include "aerial_lift/field/narrow_product.h"

#include "narrow_tiles.h"

namespace aerial_lift {

void narrowProduct(const float* a, int rows, int depth, const float* x, Eigen::Index count, float* y,
                   NarrowOutput output, const float* mask) {
#ifdef AERIAL_LIFT_NARROW_TILES
  if (rows % 8 == 0) return tiledProduct(a, rows, depth, x, count, y, output, mask);
#endif
  Eigen::Map<Eigen::MatrixXf> out(y, rows, count);
  out.noalias() = Eigen::Map<const Eigen::MatrixXf>(a, rows, depth) * Eigen::Map<const Eigen::MatrixXf>(x, depth, count);
  if (output == NarrowOutput::kRelu) out = out.cwiseMax(0.0f);
  if (output == NarrowOutput::kMaskedByPositive)
    out = (Eigen::Map<const Eigen::MatrixXf>(mask, rows, count).array() > 0.0f).select(out, 0.0f);
}

void accumulateOuterProducts(const float* d, int rows, const float* x, int depth, Eigen::Index count, float* w) {
#ifdef AERIAL_LIFT_NARROW_TILES
  if (rows % 8 == 0) return tiledOuterProducts(d, rows, x, depth, count, w);
#endif
  Eigen::Map<Eigen::MatrixXf>(w, rows, depth).noalias() +=
      Eigen::Map<const Eigen::MatrixXf>(d, rows, count) * Eigen::Map<const Eigen::MatrixXf>(x, depth, count).transpose();
}

}  // namespace aerial_lift
