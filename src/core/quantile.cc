#include "aerial_lift/core/quantile.h"

#include <algorithm>

namespace aerial_lift {

double quantile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(fraction * (values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace aerial_lift
