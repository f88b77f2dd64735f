#pragma once
// Private to the analytics module: the straight lines along which a roof steps from one plane
// region to another, fitted to the samples of the raster boundary between the two regions.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "footprint_subdivision.h"

namespace aerial_lift {

// Lines found one after the other: for each candidate direction (the given ones and the principal
// direction of the samples left) the band of width 2·tolerance across it that holds the most
// samples; the best line is kept while it holds at least min_samples, and its samples are removed.
std::vector<CutLine> fitStepLines(std::vector<Eigen::Vector2d> samples, const std::vector<Eigen::Vector2d>& directions,
                                  double tolerance, std::size_t min_samples);

}  // namespace aerial_lift
