#pragma once
// The process's peak resident memory so far (getrusage), as the benchmarks report it.

namespace aerial_lift {

double peakRssMegabytes();

}  // namespace aerial_lift
