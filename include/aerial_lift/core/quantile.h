#pragma once
// The order statistic at a fraction of a sample (no interpolation): robust extents, medians and
// error percentiles of the figures that stages report.

#include <vector>

namespace aerial_lift {

// The value of rank fraction * (n - 1) (nth_element); NaN for an empty sample (no figure: JSON
// writes it as null).
double quantile(std::vector<double> values, double fraction);

}  // namespace aerial_lift
