#pragma once
// The register tiles of the narrow products (narrow_product.h): Y = op(A X) and W += D X^T for rows
// a multiple of 8, in AVX-512 where the build of narrow_tiles.cc has it, else AVX2. Only
// narrow_product.cc calls them; they are a file of their own so that the tiles alone are built for
// AVX-512 (src/field/CMakeLists.txt) while Eigen's products everywhere else keep the project's
// AVX2 build and its sums.

#include <Eigen/Core>

#include "aerial_lift/field/narrow_product.h"

#if defined(__AVX2__) && defined(__FMA__)
#define AERIAL_LIFT_NARROW_TILES 1

namespace aerial_lift {

void tiledProduct(const float* a, int rows, int depth, const float* x, Eigen::Index count, float* y,
                  NarrowOutput output, const float* mask);
void tiledOuterProducts(const float* d, int rows, const float* x, int depth, Eigen::Index count, float* w);

}  // namespace aerial_lift

#endif
