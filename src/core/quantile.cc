#include "aerial_lift/core/quantile.h"

#include <algorithm>
#include <limits>

namespace aerial_lift {

double quantile(std::vector<double> values, double fraction) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(fraction * (values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace aerial_lift
