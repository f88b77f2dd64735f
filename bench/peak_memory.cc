#include "peak_memory.h"

#include <sys/resource.h>

namespace aerial_lift {

double peakRssMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

}  // namespace aerial_lift
